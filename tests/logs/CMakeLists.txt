# tests/logs/: the lab-log readers (test_logs): canonical CSV, ATI, Motive, ulog2csv, ULog written
# byte by byte, ROS 2 message definitions and CDR, rosbag2 sqlite3 bags, MCAP, mappings, resampling,
# clock offsets, `log inspect`, and the real instrument
# exports of the real files folder beside the checkout (WALLPUSH_REALFILES, read in place, never
# copied; each of those tests skips with a message when the folder is absent).
# The MCAP tests compress their chunks with the libraries themselves.
find_package(ZLIB REQUIRED)
find_package(zstd REQUIRED)
find_package(LZ4 REQUIRED)
file(GLOB WALLPUSH_LOGS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_logs ${WALLPUSH_LOGS_TESTS} ${PROJECT_SOURCE_DIR}/tests/register_modules.cpp)
target_include_directories(test_logs PRIVATE ${WALLPUSH_TEST_SUPPORT} ${PROJECT_SOURCE_DIR}/tests/fit)
target_link_libraries(test_logs PRIVATE wallpush::modules wallpush::sensors wallpush::fit wallpush::logs wallpush::sim2d
  wallpush::core ZLIB::ZLIB zstd::libzstd_shared LZ4::LZ4 GTest::gtest GTest::gtest_main)
target_compile_definitions(test_logs PRIVATE
  WALLPUSH_EXE="$<TARGET_FILE:wallpush>"
  WALLPUSH_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios"
  WALLPUSH_REALFILES="${PROJECT_SOURCE_DIR}/../shared/realfiles")
add_dependencies(test_logs wallpush)
# The program's refusals of real files and `log inspect`'s exit codes run the program.
wallpush_discover_tests(test_logs LABELS logs
  CLI "LogInspectCli.*" "RealMotive.LegacyRowTypedFormat11IsRefusedInOneLine"
      "RealForceTorque.HeaderOnlyShortHeaderAndHeaderlessLogsAreRefusedInOneLineEach")
