#include "common/trajectory/trajectory_codec.hpp"

#include <array>
#include <bit>
#include <cstring>
#include <tuple>

#include "common/core/error.hpp"
#include "common/geometry/transforms.hpp"

namespace tcf::trajectory {
namespace {
static_assert(std::endian::native == std::endian::little, "records are little-endian");

constexpr std::size_t kColumns = 8;  // x y z yaw vx vy vz wz

// p + v dt as the sim computes it (eq. A.22), never fused into one multiply-add (the
// volatile product): encoder and decoder must round alike on every machine.
double advance(double p, double v, double dt_s) {
  volatile double moved = v * dt_s;
  return p + moved;
}

std::array<double, kColumns> values_of(const RobotRecord& r) {
  return {r.x_m, r.y_m, r.z_m, r.yaw_rad, r.vx_mps, r.vy_mps, r.vz_mps, r.wz_radps};
}

// The prediction of column c of a robot whose previous record is `prev`, given the
// already decoded velocities of this step (columns 4-7 come first).
double predicted(std::size_t c, const RobotRecord& prev, const std::array<double, kColumns>& now,
                 double dt_s) {
  switch (c) {
    case 0:
      return advance(prev.x_m, now[4], dt_s);
    case 1:
      return advance(prev.y_m, now[5], dt_s);
    case 2:
      return advance(prev.z_m, now[6], dt_s);
    case 3:
      return geometry::wrap_angle(advance(prev.yaw_rad, now[7], dt_s));
    default:
      return values_of(prev)[c];
  }
}

// Column order: velocities first, so the poses' predictions can use them.
constexpr std::array<std::size_t, kColumns> kOrder = {4, 5, 6, 7, 0, 1, 2, 3};

template <typename T>
void put(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

class Cursor {
 public:
  explicit Cursor(std::string_view data) : data_(data) {}
  template <typename T>
  T get(const char* what) {
    need(sizeof(T), what);
    T value;
    std::memcpy(&value, data_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  std::string_view take(std::size_t n, const char* what) {
    need(n, what);
    const std::string_view part = data_.substr(at_, n);
    at_ += n;
    return part;
  }
  bool at_end() const { return at_ == data_.size(); }

 private:
  void need(std::size_t n, const char* what) const {
    if (data_.size() - at_ < n) throw InputError(std::string("record ends inside its ") + what);
  }
  std::string_view data_;
  std::size_t at_ = 0;
};

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }
double from_bits(std::uint64_t b) { return std::bit_cast<double>(b); }
}  // namespace

StepEncoder::StepEncoder(double dt_s) : dt_s_(dt_s) {
  if (!(dt_s > 0)) throw std::invalid_argument("StepEncoder: dt_s must be > 0");
}

std::string StepEncoder::encode(const StepRecord& step) {
  std::string out;
  const std::size_t n = step.robots.size();
  if (previous_.size() != n) previous_.assign(n, RobotRecord{});
  put<std::int64_t>(out, step.step);
  put<std::uint64_t>(out, bits(step.t_s) ^ bits(static_cast<double>(step.step) * dt_s_));
  put<std::uint8_t>(out, step.end_reason ? 1 : 0);
  put<std::uint32_t>(out,
                     step.end_reason ? static_cast<std::uint32_t>(step.end_reason->size()) : 0);
  if (step.end_reason) out += *step.end_reason;
  put<std::uint32_t>(out, static_cast<std::uint32_t>(n));
  for (std::size_t i = 0; i < n; ++i) put<std::int32_t>(out, step.robots[i].id ^ previous_[i].id);
  for (std::size_t i = 0; i < n; ++i) {
    put<std::int32_t>(out, step.robots[i].task_id ^ previous_[i].task_id);
  }
  for (const RobotRecord& r : step.robots) {
    put<std::uint8_t>(out, static_cast<std::uint8_t>(static_cast<int>(r.phase) | (r.lost << 4)));
  }
  for (const RobotRecord& r : step.robots) {
    put<std::uint16_t>(out, static_cast<std::uint16_t>(r.done_now.size()));
  }
  for (const RobotRecord& r : step.robots) {
    for (const int id : r.done_now) put<std::int32_t>(out, id);
  }
  std::vector<std::array<double, kColumns>> now(n);
  for (std::size_t i = 0; i < n; ++i) now[i] = values_of(step.robots[i]);
  std::vector<std::uint64_t> residual(n);
  for (const std::size_t c : kOrder) {
    for (std::size_t i = 0; i < n; ++i) {
      residual[i] = bits(now[i][c]) ^ bits(predicted(c, previous_[i], now[i], dt_s_));
    }
    for (int plane = 0; plane < 8; ++plane) {
      for (std::size_t i = 0; i < n; ++i) out += static_cast<char>(residual[i] >> (8 * plane));
    }
  }
  previous_ = step.robots;
  return out;
}

StepDecoder::StepDecoder(double dt_s) : dt_s_(dt_s) {
  if (!(dt_s > 0)) throw InputError("trajectory: dt must be > 0");
}

StepRecord StepDecoder::decode(std::string_view record) {
  Cursor in(record);
  StepRecord step;
  step.step = in.get<std::int64_t>("step");
  step.t_s =
      from_bits(in.get<std::uint64_t>("time") ^ bits(static_cast<double>(step.step) * dt_s_));
  const auto has_end = in.get<std::uint8_t>("end flag");
  const auto reason_size = in.get<std::uint32_t>("end reason size");
  if (has_end > 1 || (has_end == 0 && reason_size != 0)) throw InputError("bad end flag");
  if (has_end) step.end_reason = std::string(in.take(reason_size, "end reason"));
  const auto n = in.get<std::uint32_t>("robot count");
  if (n > record.size()) throw InputError("robot count beyond the record");
  if (previous_.size() != n) previous_.assign(n, RobotRecord{});
  step.robots.resize(n);
  for (std::uint32_t i = 0; i < n; ++i)
    step.robots[i].id = in.get<std::int32_t>("ids") ^ previous_[i].id;
  for (std::uint32_t i = 0; i < n; ++i) {
    step.robots[i].task_id = in.get<std::int32_t>("tasks") ^ previous_[i].task_id;
  }
  for (RobotRecord& r : step.robots) {
    const auto code = in.get<std::uint8_t>("phases");
    if ((code & 0x0f) > 3 || (code >> 4) > 1) throw InputError("bad phase code");
    r.phase = static_cast<Phase>(code & 0x0f);
    r.lost = (code >> 4) == 1;
  }
  for (RobotRecord& r : step.robots) r.done_now.resize(in.get<std::uint16_t>("done counts"));
  for (RobotRecord& r : step.robots) {
    for (int& id : r.done_now) id = in.get<std::int32_t>("done tasks");
  }
  std::vector<std::array<double, kColumns>> now(n);
  for (const std::size_t c : kOrder) {
    const std::string_view planes = in.take(8 * std::size_t{n}, "numbers");
    for (std::uint32_t i = 0; i < n; ++i) {
      std::uint64_t residual = 0;
      for (int plane = 0; plane < 8; ++plane) {
        residual |= std::uint64_t{static_cast<unsigned char>(planes[plane * n + i])} << (8 * plane);
      }
      now[i][c] = from_bits(residual ^ bits(predicted(c, previous_[i], now[i], dt_s_)));
    }
  }
  if (!in.at_end()) throw InputError("bytes after the last column");
  for (std::uint32_t i = 0; i < n; ++i) {
    RobotRecord& r = step.robots[i];
    std::tie(r.x_m, r.y_m, r.z_m, r.yaw_rad) =
        std::tuple(now[i][0], now[i][1], now[i][2], now[i][3]);
    std::tie(r.vx_mps, r.vy_mps, r.vz_mps, r.wz_radps) =
        std::tuple(now[i][4], now[i][5], now[i][6], now[i][7]);
  }
  previous_ = step.robots;
  return step;
}

}  // namespace tcf::trajectory
