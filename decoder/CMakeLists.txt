# Sketch -> surface. CGAL (2D constrained Delaunay triangulation) is used
# privately, in planar_patch.cpp only.
add_library(ergc_decoder
  planar_patch.cpp
  reconstruction.cpp
  smoothing.cpp
  tiling.cpp
)
add_library(ergc::decoder ALIAS ergc_decoder)
target_link_libraries(ergc_decoder PUBLIC ergc::core PRIVATE CGAL::CGAL)
