# Lists the benchmarks share; sourced. Meshes are relative to ../shared/meshes.
# The closed corpus meshes of at least 5,000 triangles of the GLB table
# (bench/glb_sizes.sh), which bench/web_decode.sh times with ten more.
glb_meshes=(good/3holes.off good/bull.off good/bunny.off good/cow.off good/elephant.off
            good/fandisk.off good/fertility.off good/homer.obj good/rocker-arm.obj good/spot.obj
            good/torus.STL good/turbine.off)
# Every GLB variant `ergc decode` writes without an embedded sketch, as
# name:decode flags, in the order the tables show them (bench/glb_variants.sh,
# bench/gltf_clients.sh).
glb_variants=("draco:" "draco_flat:--no-normals"
              "meshopt:--compress meshopt" "meshopt_flat:--compress meshopt --no-normals"
              "quantized:--compress none" "quantized_flat:--compress none --no-normals"
              "float:--compress none --position-bits 0")
