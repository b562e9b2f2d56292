find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests mirror lib/ folder by folder: tests/io/DictionaryTest.cpp tests lib/io/Dictionary.
file(GLOB_RECURSE SPH_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Test.cpp)
# tests/parallel/ is parallelTests' (below): unitTests never starts MPI.
list(FILTER SPH_UNIT_TESTS EXCLUDE REGEX "/tests/parallel/")
file(GLOB SPH_TEST_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_executable(unitTests ${SPH_UNIT_TESTS} ${SPH_TEST_SUPPORT})
target_include_directories(unitTests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# VtkWriterTest reads the written files back with VTK itself, the .pvtp with its parallel reader.
find_package(VTK 9 REQUIRED COMPONENTS IOParallelXML)
target_link_libraries(unitTests PRIVATE sph::generate sph::stability sph::vtk sph::cli
                                        ${VTK_LIBRARIES} VTK::IOParallelXML GTest::gmock
                                        GTest::gtest GTest::gtest_main)
target_compile_definitions(unitTests PRIVATE SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             SPH_BINARY_DIR="${PROJECT_BINARY_DIR}")
gtest_discover_tests(unitTests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# lib/parallel's tests, with MPI started by their main (one rank): ctest names them parallel.*.
file(GLOB SPH_PARALLEL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/parallel/*.cpp)
add_executable(parallelTests ${SPH_PARALLEL_TESTS})
target_include_directories(parallelTests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(parallelTests PRIVATE sph::parallel GTest::gmock GTest::gtest)
gtest_discover_tests(parallelTests TEST_PREFIX parallel. DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS unit)

# Whole-chain tests on coarse versions of the cases: tests/cases/<name>.sh, run by ctest.
# ctest -j starts the costliest tests first, from the times of its last run or, in a fresh
# build, from COST: the case tests before the unit tests, the longest of them first (their
# seconds on a loaded 2-core machine), so that no long test runs alone at the end.
set(SPH_LONG_CASE_TESTS parallelSolve 420 hellerSlide2D 290 hellerSlide3D 250 soilColumn3D 120
                        badInputGenerate 95 reservoirSlide3D 90 backToBack2D 85 solitaryWave2D 70
                        soilColumn2D 65)
file(GLOB SPH_CASE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases/*.sh)
foreach(script ${SPH_CASE_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME case.${name} COMMAND bash ${script} ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  set(cost 10)
  list(FIND SPH_LONG_CASE_TESTS ${name} at)
  if(at GREATER_EQUAL 0)
    math(EXPR at "${at} + 1")
    list(GET SPH_LONG_CASE_TESTS ${at} cost)
  endif()
  set_tests_properties(case.${name} PROPERTIES LABELS case TIMEOUT 900 COST ${cost})
endforeach()

# The installed package as another project uses it (tests/consumer/run.sh). Not under the
# sanitizers: the installed targets do not carry this build's -fsanitize flags.
if(NOT SPH_SANITIZE)
  add_test(NAME install.consumer
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.sh ${PROJECT_SOURCE_DIR}
                   ${PROJECT_BINARY_DIR} ${CMAKE_COMMAND} ${CMAKE_CXX_COMPILER}
                   "${CMAKE_CXX_COMPILER_LAUNCHER}")
  set_tests_properties(install.consumer PROPERTIES LABELS install TIMEOUT 300)
endif()

# Benchmarks are programs, never timed assertions in the test suite.
add_executable(sphBenchmark benchmark/sphBenchmark.cpp)
target_link_libraries(sphBenchmark PRIVATE sph::probes sph::cli)

# Test-only tools the case tests call (tests/tools/<name>.cpp): checkParticles reads every
# time folder of a case and compares particle states (share/docs/reliability.md).
file(GLOB SPH_TEST_TOOLS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/*.cpp)
foreach(src ${SPH_TEST_TOOLS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE sph::core)
endforeach()
