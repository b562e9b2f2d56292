cmake_minimum_required(VERSION 3.25)
project(sphSoilWater VERSION 0.1 LANGUAGES CXX)

# Release by default: users run hours-long simulations with these binaries.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SPH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SPH_BUILD_TESTS "Build the unit and case tests" ON)
option(SPH_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; share/scripts/fuzz.sh)" OFF)

# Portable x86-64 code: no -march=native, the binaries must run on any machine of this kind.
add_compile_options(-Wall -Wextra)
# sqrt as the bare instruction: the library never reads errno, and the call that sets it on a
# negative argument would sit in every pair loop and force its loop invariants back to memory.
# IEEE sqrt either way: the same results.
add_compile_options(-fno-math-errno)
if(SPH_SANITIZE)
  # -O1 -g1 (line tables for the reports' stack traces) after the build type's flags: the
  # heaviest translation unit compiles in 1 min instead of 4 at -O2 -g, the CI's critical path.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -O1 -g1)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
# sph::core needs Eigen and OpenMP only; VTK (sph::vtk), Boost (sph::cli), gmsh
# (sph::generate) and MPI with Zoltan (sph::parallel) each belong to one target
# (lib/CMakeLists.txt, share/docs/library.md).
find_package(OpenMP REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
find_package(Gmsh REQUIRED)
# The C API (Zoltan is a C library) through the CXX component: the project enables no C.
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(Zoltan REQUIRED)

include(GNUInstallDirs)
set(SPH_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/sphSoilWater)
add_subdirectory(lib)
add_subdirectory(apps)

# find_package(sphSoilWater) in other projects: the config, its version file and the gmsh
# finders it uses for sph::generate and sph::parallel.
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/sphSoilWaterConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/sphSoilWaterConfig.cmake
                              INSTALL_DESTINATION ${SPH_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/sphSoilWaterConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/sphSoilWaterConfig.cmake
              ${PROJECT_BINARY_DIR}/sphSoilWaterConfigVersion.cmake cmake/FindGmsh.cmake
              cmake/FindZoltan.cmake
        DESTINATION ${SPH_INSTALL_CMAKEDIR})

if(SPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SPH_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
