# Mesh against mesh: sampled symmetric distances and self-intersection, by
# CGAL (AABB tree, Polygon Mesh Processing), privately in mesh_distance.cpp.
add_library(ergc_compare
  mesh_distance.cpp
)
add_library(ergc::compare ALIAS ergc_compare)
target_link_libraries(ergc_compare PUBLIC ergc::core PRIVATE CGAL::CGAL)
