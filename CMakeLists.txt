cmake_minimum_required(VERSION 3.25)
project(railnoise VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(RAILNOISE_BUILD_TESTS "Build the test suite" ON)
option(RAILNOISE_BUILD_BENCH "Build the benchmarks" ON)
# Portable by default (a binary built here runs on any x86-64; the time loop's kernels dispatch to
# AVX2/FMA at run time, src/railnoise/core/dispatch.hpp). ON: -march=native for the last per cent.
option(RAILNOISE_NATIVE "Optimise for the build machine's CPU (the binary may not run elsewhere)" OFF)
# AddressSanitizer and UndefinedBehaviorSanitizer on everything (make sanitize, .ci/run): any
# finding stops the program (-fno-sanitize-recover). The Python module is not built with them.
option(RAILNOISE_SANITIZE "Build with ASan and UBSan" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(CLI11 REQUIRED)
# Debian's Python (its numpy, pytest and matplotlib come from Debian packages), not one earlier on PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
set(BLA_VENDOR OpenBLAS)
find_package(LAPACK REQUIRED)
find_package(ZLIB REQUIRED)                # CRC-32 of a sweep's files (resumable sweeps)
find_package(Boost 1.74 REQUIRED)          # header-only Boost.Math: Student t quantiles
# railnoise sweep under mpirun / srun (OpenMPI from Debian); only the executable links it.
option(RAILNOISE_MPI "Build railnoise sweep with MPI (mpirun -np N railnoise sweep STUDY)" ON)
if(RAILNOISE_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
endif()

# One library with one folder per subsystem (see docs/architecture.md).
# RAILNOISE_ONLY_MODULES="core;signal" builds just those folders and their tests (parallel work).
set(RAILNOISE_ONLY_MODULES "" CACHE STRING "Build only these src/railnoise modules and their tests")
if(RAILNOISE_ONLY_MODULES)
  set(RAILNOISE_SOURCES "")
  foreach(m core ${RAILNOISE_ONLY_MODULES})
    file(GLOB_RECURSE s CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/railnoise/${m}/*.cpp)
    list(APPEND RAILNOISE_SOURCES ${s})
  endforeach()
else()
  file(GLOB_RECURSE RAILNOISE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/railnoise/*.cpp)
endif()
list(FILTER RAILNOISE_SOURCES EXCLUDE REGEX "/sweep/mpi\\.cpp$")
add_library(railnoise_lib STATIC ${RAILNOISE_SOURCES})
# Position-independent: the library is linked into the Python extension as well.
set_target_properties(railnoise_lib PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(railnoise_lib PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(railnoise_lib PUBLIC Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json
                      PkgConfig::FFTW3 PkgConfig::TOMLPP lapacke ${LAPACK_LIBRARIES} ZLIB::ZLIB Boost::headers)
target_compile_definitions(railnoise_lib PUBLIC RAILNOISE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           RAILNOISE_VERSION="${PROJECT_VERSION}" EIGEN_MPL2_ONLY)
target_compile_options(railnoise_lib PUBLIC -Wall -Wextra -Wno-unused-parameter)
if(RAILNOISE_NATIVE)
  target_compile_options(railnoise_lib PUBLIC -march=native)
  target_compile_definitions(railnoise_lib PUBLIC RAILNOISE_NATIVE_BUILD)
endif()
if(RAILNOISE_SANITIZE)
  set(RAILNOISE_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_compile_options(railnoise_lib PUBLIC ${RAILNOISE_SANITIZE_FLAGS})
  target_link_options(railnoise_lib PUBLIC ${RAILNOISE_SANITIZE_FLAGS})
endif()

if(NOT RAILNOISE_ONLY_MODULES)
  # The built-in default case is the bundled seed 000 case, embedded at build time.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cases/insulated_joint_100kmh.toml)
  file(READ ${PROJECT_SOURCE_DIR}/cases/insulated_joint_100kmh.toml RAILNOISE_DEFAULT_CASE_TEXT)
  configure_file(apps/railnoise/default_case.cpp.in ${CMAKE_BINARY_DIR}/generated/default_case.cpp @ONLY)
  add_executable(railnoise apps/railnoise/main.cpp ${CMAKE_BINARY_DIR}/generated/default_case.cpp)
  target_link_libraries(railnoise PRIVATE railnoise_lib CLI11::CLI11)
  if(RAILNOISE_MPI)
    target_sources(railnoise PRIVATE src/railnoise/sweep/mpi.cpp)
    target_link_libraries(railnoise PRIVATE MPI::MPI_CXX)
    target_compile_definitions(railnoise PRIVATE RAILNOISE_HAVE_MPI)
  endif()
endif()

if(RAILNOISE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(fuzz)
endif()
if(NOT RAILNOISE_ONLY_MODULES AND NOT RAILNOISE_SANITIZE)
  add_subdirectory(python)
endif()
if(RAILNOISE_BUILD_BENCH AND NOT RAILNOISE_ONLY_MODULES)
  add_subdirectory(bench)
endif()
