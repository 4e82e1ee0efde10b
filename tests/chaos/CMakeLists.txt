# The short chaos run (issue: "a short version (3 runs) is a ctest"): three missions of
# scripts/chaos.sh with SIGKILLs of the sim and the coordinator (the processes that resume)
# at drawn steps, a request burst or a loss where drawn. It fails unless every run completes
# with no task lost, every request is answered as asked and every trajectory without a burst
# equals its unkilled run byte for byte.
# Domain: kChaosShort in tests/dds_domains.hpp.
add_test(NAME chaos_short
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/chaos.sh 3 7 --out ${CMAKE_BINARY_DIR}/chaos-short
    --domain 30 --bin ${CMAKE_BINARY_DIR}/bin --timeout 400 --targets sim,coordinator)
set_tests_properties(chaos_short PROPERTIES TIMEOUT 1500 LABELS "chaos;integration"
  ENVIRONMENT "CYCLONEDDS_URI=file://${PROJECT_SOURCE_DIR}/configs/dds/loopback.xml")
