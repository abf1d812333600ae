# Sketch -> surface. CGAL is used privately: the 2D constrained Delaunay
# triangulation in planar_patch.cpp, triangle intersection in patch_crossing.cpp.
add_library(ergc_decoder
  box_index.cpp
  loop_cuts.cpp
  patch_crossing.cpp
  planar_patch.cpp
  reconstruction.cpp
  smoothing.cpp
  tiling.cpp
  topology_check.cpp
  untangle.cpp
)
add_library(ergc::decoder ALIAS ergc_decoder)
target_link_libraries(ergc_decoder PUBLIC ergc::core PRIVATE CGAL::CGAL)
