cmake_minimum_required(VERSION 3.25)
project(ogsgg_studio VERSION 0.1.0 LANGUAGES CXX)

option(OGSGG_BUILD_GUI "Build the Qt studio (ogsgg-studio) and its tests" ON)
option(OGSGG_BUILD_TESTS "Build the unit tests" ON)
option(OGSGG_BUILD_BENCH "Build the Google Benchmark programs in tests/bench" ON)
option(OGSGG_TRAINING "Build core/train and `ogsgg train` with LibTorch when it is found" ON)
option(OGSGG_NATIVE "Compile for this machine's CPU (-march=native); Eigen is several times faster with it" ON)
option(OGSGG_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer (no recovery)" OFF)
option(OGSGG_FUZZ "Build the libFuzzer targets in tests/fuzz (clang; implies ASan and UBSan; no GUI)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(OGSGG_CCACHE ccache)
if(OGSGG_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${OGSGG_CCACHE}")
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(OgsggHelpers)

find_package(PkgConfig REQUIRED)
pkg_check_modules(RAPTOR2 REQUIRED IMPORTED_TARGET raptor2)
pkg_check_modules(LZMA REQUIRED IMPORTED_TARGET liblzma)
pkg_check_modules(LIBXML2 REQUIRED IMPORTED_TARGET libxml-2.0)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(simdjson REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)
pkg_check_modules(GVC REQUIRED IMPORTED_TARGET libgvc)
find_package(tomlplusplus REQUIRED)

# Shared objects loaded at run time (the CLI's command modules, the image codecs) go in lib/ of
# the build tree, and every executable finds them there through its run path. Only libraries a
# target really calls are recorded as needed (start-up time is a feature of the CLI).
set(OGSGG_MODULE_DIR "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_BUILD_RPATH "${OGSGG_MODULE_DIR}")
add_link_options(LINKER:--as-needed)
# The core libraries are static and linked into those modules too.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# Every target links this: language level, warnings, Qt hygiene.
add_library(ogsgg_defaults INTERFACE)
target_compile_features(ogsgg_defaults INTERFACE cxx_std_20)
# Aggregates whose later members have default initializers ({cls, box} for a SceneObject with no score) are
# initialised on purpose: -Wextra's missing-field-initializers would flag every such brace list.
target_compile_options(ogsgg_defaults INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wold-style-cast -Wno-missing-field-initializers)
target_compile_definitions(ogsgg_defaults INTERFACE QT_NO_CAST_FROM_ASCII QT_NO_CAST_TO_ASCII)
target_include_directories(ogsgg_defaults INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
if(OGSGG_NATIVE)
  target_compile_options(ogsgg_defaults INTERFACE -march=native)
endif()
# Sanitizers reach every target, third-party code compiled here included.
if(OGSGG_SANITIZE OR OGSGG_FUZZ)
  set(OGSGG_SAN_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  if(OGSGG_FUZZ)
    list(APPEND OGSGG_SAN_FLAGS -fsanitize=fuzzer-no-link)
  endif()
  add_compile_options(${OGSGG_SAN_FLAGS})
  add_link_options(-fsanitize=address,undefined)
  message(STATUS "Sanitizers: ${OGSGG_SAN_FLAGS}")
endif()

set(OGSGG_WITH_TORCH OFF)
if(OGSGG_TRAINING)
  find_package(Torch QUIET)
  if(Torch_FOUND)
    set(OGSGG_WITH_TORCH ON)
    message(STATUS "LibTorch found: building core/train and ogsgg train")
  else()
    message(STATUS "LibTorch not found: core/train and ogsgg train are skipped (apt-get install libtorch-dev)")
  endif()
endif()

if(OGSGG_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

add_subdirectory(core)
if(OGSGG_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Test Concurrent Charts)
  add_subdirectory(widgets)
else()
  message(STATUS "OGSGG_BUILD_GUI=OFF: building the core, the CLI and their tests only")
endif()
add_subdirectory(app)

if(OGSGG_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(OGSGG_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
