# One job per tool; the case directory is the interface between them. Every tool links
# sph::cli (its command line) and the library targets of its job (share/docs/library.md); a
# new tool links them all until it gets a line here.
set(SPH_TOOL_LIBS_sphGenerate sph::generate)
set(SPH_TOOL_LIBS_sphProbe sph::probes)
set(SPH_TOOL_LIBS_sphSafetyFactor sph::stability)
set(SPH_TOOL_LIBS_sphSolve sph::probes sph::parallel) # -parallel: MPI started only then
set(SPH_TOOL_LIBS_sphToVTK sph::vtk)
set(SPH_TOOL_LIBS_sphDecompose sph::parallel)
set(SPH_TOOL_LIBS_sphReconstruct sph::core)
file(GLOB SPH_APPS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${SPH_APPS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  if(NOT DEFINED SPH_TOOL_LIBS_${name})
    set(SPH_TOOL_LIBS_${name} sph::generate sph::stability sph::vtk)
  endif()
  target_link_libraries(${name} PRIVATE sph::cli ${SPH_TOOL_LIBS_${name}})
  install(TARGETS ${name})
endforeach()
