# libFuzzer targets (SPH_FUZZ=ON, clang only): share/scripts/fuzz.sh configures build-fuzz,
# builds them and runs each on its seed corpus (tests/fuzz/corpus/<target>/).
# They compile the readers (and the .geo scanner) they fuzz from source, instrumented, and need nothing but Eigen:
# no VTK, gmsh or OpenMP.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SPH_FUZZ=ON needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()

set(SPH_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                   -fno-omit-frame-pointer -g)
add_library(sphFuzzIO OBJECT ${PROJECT_SOURCE_DIR}/lib/io/Dictionary.cpp
                             ${PROJECT_SOURCE_DIR}/lib/io/ParticleFile.cpp
                             ${PROJECT_SOURCE_DIR}/lib/core/ParticleSet.cpp
                             ${PROJECT_SOURCE_DIR}/lib/generate/GeoTokens.cpp
                             ${PROJECT_SOURCE_DIR}/lib/generate/GeoScriptScan.cpp)
target_include_directories(sphFuzzIO PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(sphFuzzIO PUBLIC Eigen3::Eigen)
target_compile_options(sphFuzzIO PUBLIC ${SPH_FUZZ_FLAGS})

foreach(target fuzzDictionary fuzzParticleFile fuzzGeoScan)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE sphFuzzIO)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
