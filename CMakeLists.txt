cmake_minimum_required(VERSION 3.25)
project(coexplore VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# No fused multiply-adds: GCC contracts a * b + c into FMA even in ISO C++ mode where the target
# has it (the AVX-512 clone of the multigrid kernels), which would make results depend on the
# processor.
add_compile_options(-ffp-contract=off)

option(COEXPLORE_BUILD_TESTS "Build the test suite" ON)
option(COEXPLORE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# AddressSanitizer and UndefinedBehaviorSanitizer without recovery (make test-sanitize).
option(COEXPLORE_SANITIZE "Build everything with ASan and UBSan, stopping at the first finding" OFF)
if(COEXPLORE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# libFuzzer targets for the file loaders (make fuzz): clang only, with ASan and UBSan.
option(COEXPLORE_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)
if(COEXPLORE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "COEXPLORE_FUZZ needs clang (CXX=clang++); this is ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

set(COEX_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Werror)

file(GLOB_RECURSE COEX_SOURCES CONFIGURE_DEPENDS src/coexplore/*.cpp)
add_library(coexplore_core STATIC ${COEX_SOURCES})
set_target_properties(coexplore_core PROPERTIES OUTPUT_NAME coexplore)
target_include_directories(coexplore_core PUBLIC src)
target_compile_options(coexplore_core PRIVATE ${COEX_WARNINGS})
find_package(Threads REQUIRED)
target_link_libraries(coexplore_core PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json PNG::PNG PkgConfig::CAIRO Threads::Threads)

file(GLOB COEX_APP_SOURCES CONFIGURE_DEPENDS apps/*.cpp)
add_executable(coexplore ${COEX_APP_SOURCES})
target_compile_options(coexplore PRIVATE ${COEX_WARNINGS})
target_link_libraries(coexplore PRIVATE coexplore_core CLI11::CLI11)

if(COEXPLORE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  file(GLOB_RECURSE COEX_TEST_SOURCES CONFIGURE_DEPENDS tests/*.cpp)
  add_executable(coexplore_tests ${COEX_TEST_SOURCES})
  target_compile_options(coexplore_tests PRIVATE ${COEX_WARNINGS})
  target_compile_definitions(coexplore_tests PRIVATE
    COEX_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/tests/data"
    COEX_CLI_PATH="$<TARGET_FILE:coexplore>")
  target_link_libraries(coexplore_tests PRIVATE coexplore_core GTest::gtest GTest::gtest_main)
  add_dependencies(coexplore_tests coexplore)
  include(GoogleTest)
  gtest_discover_tests(coexplore_tests DISCOVERY_TIMEOUT 60)
  # The experiment scripts' own logic on hand-made inputs (tests/scripts/, Python's unittest).
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME Scripts.Teams COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/scripts/teams_test.py)
  # The short form of the soak (scripts/soak.sh runs 200): six explorations covering every world,
  # mode and planner, 15 simulated seconds each, two of them repeated for determinism.
  add_test(NAME Soak.SixShortRunsEveryWorldModeAndPlanner
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/soak.sh --runs 6 --determinism 2 --time-limit 15 --jobs 1
                   --bin $<TARGET_FILE:coexplore> --out ${CMAKE_CURRENT_BINARY_DIR}/soak-short)
  # The quick map corpus: the ROS maps and two MovingAI maps, team and UGV alone, no collision
  # and no error. Under the sanitizers (ten times slower) the same runs stop after 30 s.
  if(COEXPLORE_SANITIZE)
    set(COEX_CORPUS_MAX_TIME 30)
  else()
    set(COEX_CORPUS_MAX_TIME 1200)
  endif()
  add_test(NAME Corpus.QuickSubsetHasNoCollisionAndNoError
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/corpus.sh --quick --check --jobs 1 --max-time ${COEX_CORPUS_MAX_TIME}
                   --bin $<TARGET_FILE:coexplore> --out ${CMAKE_CURRENT_BINARY_DIR}/corpus-quick)
endif()

# The ROS 1 nodes (ros/), when Debian's ROS 1 packages are present; the core builds without.
option(COEXPLORE_BUILD_ROS "Build the ROS 1 nodes and run --bag when ROS 1 is installed" ON)
if(COEXPLORE_BUILD_ROS AND NOT COEXPLORE_FUZZ)
  pkg_check_modules(ROS IMPORTED_TARGET roscpp tf2_ros)
  if(ROS_FOUND)
    add_subdirectory(ros)
    target_compile_definitions(coexplore PRIVATE COEX_HAVE_ROS=1)
    target_link_libraries(coexplore PRIVATE coexplore_ros)
  else()
    message(STATUS "ROS 1 not found: no ROS nodes, no run --bag (scripts/setup.sh installs ROS 1)")
  endif()
endif()

if(COEXPLORE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB COEX_BENCH_SOURCES CONFIGURE_DEPENDS bench/bench_*.cpp)
  list(REMOVE_ITEM COEX_BENCH_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_ugv_calls.cpp ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_team_decide.cpp)
  foreach(src ${COEX_BENCH_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_compile_options(${name} PRIVATE ${COEX_WARNINGS})
    target_link_libraries(${name} PRIVATE coexplore_core benchmark::benchmark benchmark::benchmark_main)
  endforeach()
  # The replay of recorded UGV planning calls and the team's per-frame work on whole runs print
  # their own statistics.
  foreach(name bench_ugv_calls bench_team_decide)
    add_executable(${name} bench/${name}.cpp)
    target_compile_options(${name} PRIVATE ${COEX_WARNINGS})
    target_link_libraries(${name} PRIVATE coexplore_core)
  endforeach()
endif()

if(COEXPLORE_FUZZ)
  file(GLOB COEX_FUZZ_SOURCES CONFIGURE_DEPENDS fuzz/fuzz_*.cpp)
  foreach(src ${COEX_FUZZ_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_compile_options(${name} PRIVATE ${COEX_WARNINGS})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${name} PRIVATE coexplore_core)
  endforeach()
endif()
