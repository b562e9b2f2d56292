# Another project that uses the installed library, as the README shows: configured by the test
# install.consumer (tests/consumer/run.sh) against a fresh `cmake --install` of this build.
cmake_minimum_required(VERSION 3.25)
project(sphConsumer LANGUAGES CXX)

# Components beyond the core to ask for as well (vtk cli generate): their targets must exist.
set(SPH_COMPONENTS "" CACHE STRING "sphSoilWater components to find besides the core")
find_package(sphSoilWater 0.1 REQUIRED COMPONENTS ${SPH_COMPONENTS})
foreach(component IN LISTS SPH_COMPONENTS)
  if(NOT TARGET sph::${component})
    message(FATAL_ERROR "find_package(sphSoilWater COMPONENTS ${component}) gave no sph::${component}")
  endif()
endforeach()

add_executable(fallingBlock fallingBlock.cpp)
target_link_libraries(fallingBlock PRIVATE sph::core)
