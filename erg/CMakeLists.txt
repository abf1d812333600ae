add_library(ergc_erg
  arcs.cpp
  classification.cpp
  containment.cpp
  contours.cpp
  heights.cpp
  invariants.cpp
  levels.cpp
  prepared_mesh.cpp
  reeb_graph.cpp
  refinement.cpp
  regions.cpp
  representatives.cpp
  retiled_mesh.cpp
)
add_library(ergc::erg ALIAS ergc_erg)
target_link_libraries(ergc_erg PUBLIC ergc::core PRIVATE CGAL::CGAL)
