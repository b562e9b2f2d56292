# Finds Zoltan (zoltan.h and its library) and defines the imported target Zoltan::Zoltan.
# Debian's libtrilinos-zoltan-dev puts the header under include/trilinos and names the library
# trilinos_zoltan; its own ZoltanConfig.cmake drags in the rest of Trilinos' package files.
# sphSoilWaterConfig.cmake installs this file beside itself for sph::parallel.
set(MPI_CXX_SKIP_MPICXX ON) # the C API only (the deprecated C++ bindings are not wanted)
find_package(MPI QUIET COMPONENTS CXX)
find_path(ZOLTAN_INCLUDE_DIR zoltan.h PATH_SUFFIXES trilinos)
find_library(ZOLTAN_LIBRARY NAMES zoltan trilinos_zoltan)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(Zoltan REQUIRED_VARS ZOLTAN_LIBRARY ZOLTAN_INCLUDE_DIR
                                                       MPI_CXX_FOUND)
if(Zoltan_FOUND AND NOT TARGET Zoltan::Zoltan)
  add_library(Zoltan::Zoltan UNKNOWN IMPORTED)
  set_target_properties(Zoltan::Zoltan PROPERTIES IMPORTED_LOCATION "${ZOLTAN_LIBRARY}"
                                                  INTERFACE_INCLUDE_DIRECTORIES "${ZOLTAN_INCLUDE_DIR}"
                                                  INTERFACE_LINK_LIBRARIES MPI::MPI_CXX)
endif()
mark_as_advanced(ZOLTAN_INCLUDE_DIR ZOLTAN_LIBRARY)
