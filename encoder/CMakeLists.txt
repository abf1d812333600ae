add_library(ergc_encoder
  sketch_builder.cpp
)
add_library(ergc::encoder ALIAS ergc_encoder)
target_link_libraries(ergc_encoder PUBLIC ergc::core ergc::erg)
