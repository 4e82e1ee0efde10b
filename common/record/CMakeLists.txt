# MCAP recordings (no DDS): a writer to the MCAP spec (records, chunks with message indexes,
# summary with statistics and indexes, CRC32s) with zstd or uncompressed chunks.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
file(GLOB record_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tcf_record ${record_sources})
target_include_directories(tcf_record PUBLIC ${TCF_SOURCE_DIR})
target_link_libraries(tcf_record PRIVATE PkgConfig::ZSTD)
