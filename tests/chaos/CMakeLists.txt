# The short chaos run: three missions (16T-3R, 16T-3R-2UGV and the generated 30-robot fleet
# in agent hosts of 10) of scripts/chaos.sh with SIGKILLs of any process (sim, coordinator,
# an agent process: each resumes) at drawn steps, a request burst or a loss where drawn. It
# fails unless every run completes with no task lost, every request is answered as asked and
# every trajectory without a burst equals its unkilled run byte for byte.
# Domain: kChaosShort in tests/dds_domains.hpp.
add_test(NAME chaos_short
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/chaos.sh 3 7 --out ${CMAKE_BINARY_DIR}/chaos-short
    --domain 30 --bin ${CMAKE_BINARY_DIR}/bin --timeout 400)
set_tests_properties(chaos_short PROPERTIES TIMEOUT 1500 LABELS "chaos;integration"
  ENVIRONMENT "CYCLONEDDS_URI=file://${PROJECT_SOURCE_DIR}/configs/dds/loopback.xml")
