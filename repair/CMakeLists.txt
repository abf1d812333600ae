# CGAL's polygon-soup repair and hole filling live in this one translation unit.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_library(ergc_repair
  mesh_repair.cpp
)
add_library(ergc::repair ALIAS ergc_repair)
target_link_libraries(ergc_repair PUBLIC ergc::core PRIVATE CGAL::CGAL Eigen3::Eigen)
target_compile_definitions(ergc_repair PRIVATE CGAL_EIGEN3_ENABLED)
