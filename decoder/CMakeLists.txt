# Sketch -> surface. CGAL is used privately: the 2D constrained Delaunay
# triangulation in planar_patch.cpp, triangle intersection in patch_crossing.cpp.
add_library(ergc_decoder
  band_choice.cpp
  blending.cpp
  box_index.cpp
  corridors.cpp
  fallback_patches.cpp
  lifted_patch.cpp
  loop_cuts.cpp
  patch_acceptance.cpp
  patch_crossing.cpp
  patch_search.cpp
  planar_patch.cpp
  reconstruction.cpp
  rings.cpp
  smoothing.cpp
  split_patch.cpp
  surface_under_construction.cpp
  tiling.cpp
  topology_check.cpp
  untangle.cpp
)
add_library(ergc::decoder ALIAS ergc_decoder)
target_link_libraries(ergc_decoder PUBLIC ergc::core PRIVATE CGAL::CGAL)

# Decimation after blending, with OpenMesh's Decimater: a target of its own,
# which the WebAssembly build (web/) leaves out.
add_library(ergc_decimation decimation.cpp)
add_library(ergc::decimation ALIAS ergc_decimation)
target_link_libraries(ergc_decimation PUBLIC ergc::core PRIVATE ergc::decoder OpenMeshCore OpenMeshTools)
