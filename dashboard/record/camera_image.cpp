#include "dashboard/record/camera_image.hpp"

// jpeglib.h needs FILE and size_t declared first.
#include <jpeglib.h>

#include <cstddef>
#include <cstdio>
#include <cstdlib>

#include "common/record/mcap_records.hpp"

namespace tcf::dash {

std::string encode_jpeg_gray(const std::uint8_t* pixels, int width, int height, int quality) {
  jpeg_compress_struct cinfo{};
  jpeg_error_mgr jerr{};
  cinfo.err = jpeg_std_error(&jerr);
  jpeg_create_compress(&cinfo);
  unsigned char* buffer = nullptr;
  unsigned long size = 0;
  jpeg_mem_dest(&cinfo, &buffer, &size);
  cinfo.image_width = static_cast<JDIMENSION>(width);
  cinfo.image_height = static_cast<JDIMENSION>(height);
  cinfo.input_components = 1;
  cinfo.in_color_space = JCS_GRAYSCALE;
  jpeg_set_defaults(&cinfo);
  jpeg_set_quality(&cinfo, quality, TRUE);
  jpeg_start_compress(&cinfo, TRUE);
  while (cinfo.next_scanline < cinfo.image_height) {
    JSAMPROW row = const_cast<JSAMPROW>(pixels + static_cast<std::size_t>(cinfo.next_scanline) *
                                                     static_cast<std::size_t>(width));
    jpeg_write_scanlines(&cinfo, &row, 1);
  }
  jpeg_finish_compress(&cinfo);
  std::string out(reinterpret_cast<const char*>(buffer), size);
  jpeg_destroy_compress(&cinfo);
  std::free(buffer);
  return out;
}

std::string compressed_image_schema() {
  return "module sensor_msgs {\nmodule msg {\n"
         "struct CompressedImage {\n  std_msgs::msg::Header header;\n  string format;\n"
         "  sequence<octet> data;\n};\n};\n};\n"
         "module std_msgs {\nmodule msg {\n"
         "struct Header {\n  builtin_interfaces::msg::Time stamp;\n  string frame_id;\n};\n};\n};\n"
         "module builtin_interfaces {\nmodule msg {\n"
         "struct Time {\n  long sec;\n  unsigned long nanosec;\n};\n};\n};\n";
}

namespace {

/// CDR string: uint32 length with the terminating NUL, the bytes, NUL; then padding so the
/// next 4-byte field is aligned (offsets count from after the encapsulation header).
void cdr_string(record::Bytes& b, std::size_t& at, const std::string& s) {
  b.u32(static_cast<std::uint32_t>(s.size() + 1));
  b.raw(s);
  b.u8(0);
  at += 4 + s.size() + 1;
  while (at % 4 != 0) {
    b.u8(0);
    ++at;
  }
}

}  // namespace

std::string compressed_image_cdr(std::uint64_t stamp_ns, const std::string& frame_id,
                                 const std::string& format, const std::string& data) {
  record::Bytes b;
  b.raw(std::string("\x00\x01\x00\x00", 4));  // CDR_LE
  b.u32(static_cast<std::uint32_t>(stamp_ns / 1000000000u));
  b.u32(static_cast<std::uint32_t>(stamp_ns % 1000000000u));
  std::size_t at = 8;
  cdr_string(b, at, frame_id);
  cdr_string(b, at, format);
  b.u32(static_cast<std::uint32_t>(data.size()));
  b.raw(data);
  return b.take();
}

}  // namespace tcf::dash
