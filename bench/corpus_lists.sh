# Mesh lists the benchmarks share, relative to ../shared/meshes; sourced.
# The closed corpus meshes of at least 5,000 triangles of the GLB table
# (bench/glb_sizes.sh), which bench/web_decode.sh times with ten more.
glb_meshes=(good/3holes.off good/bull.off good/bunny.off good/cow.off good/elephant.off
            good/fandisk.off good/fertility.off good/homer.obj good/rocker-arm.obj good/spot.obj
            good/torus.STL good/turbine.off)
