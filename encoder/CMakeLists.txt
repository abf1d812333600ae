add_library(ergc_encoder
  contour_simplification.cpp
  direction_choice.cpp
  error_bounded.cpp
  reach_simplification.cpp
  quantization.cpp
  section_selection.cpp
  sketch_builder.cpp
  sketch_encoder.cpp
)
add_library(ergc::encoder ALIAS ergc_encoder)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_link_libraries(ergc_encoder PUBLIC ergc::core ergc::erg PRIVATE CGAL::CGAL Eigen3::Eigen)
