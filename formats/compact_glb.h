// The small GLB `ergc decode` writes by default: quantized positions
// (KHR_mesh_quantization), smooth normals, vertex cache and fetch order, and
// optionally the buffers compressed with EXT_meshopt_compression
// (meshoptimizer's codecs). The JSON is assembled by hand (no tinygltf), so
// nothing is written that the file does not need.
#pragma once

#include <string>

#include "ergc/mesh.h"
#include "ergc/status.h"
#include "formats/sketch_glb.h"

namespace ergc::formats {

struct CompactGlbOptions {
  //! Bits per quantized coordinate, 1 to 16, stored as unsigned shorts with
  //! the dequantizing scale and translation on the node (one scale for the
  //! three axes, so normals need no correction); 0 keeps float positions.
  int position_bits = 14;
  bool normals = true;  //!< area-weighted vertex normals as normalized bytes
                        //!< (octahedral-filtered under meshopt)
  bool meshopt = true;  //!< EXT_meshopt_compression of every buffer view
  //! When set, also carries this sketch (ERGC_sketch, formats/sketch_glb.h).
  const GlbSketch* sketch = nullptr;
};

//! The GLB bytes of `mesh` as one indexed triangle primitive. Triangles are
//! reordered for the vertex cache (meshopt_optimizeVertexCache) and vertices
//! for fetch (meshopt_optimizeVertexFetchRemap, which also drops unreferenced
//! ones); indices are 16-bit when the vertices allow. With meshopt, each
//! buffer view is compressed (ATTRIBUTES for positions and normals, TRIANGLES
//! for indices) into the GLB's binary chunk and describes its decoded layout
//! in a second, fallback buffer that holds no data, with the extension
//! required, as gltfpack writes it: a loader without meshopt refuses the file
//! instead of showing garbage. Fails with kInternal when the mesh breaks its
//! invariant or has no triangle.
Expected<std::string> write_compact_glb(const Mesh& mesh, const CompactGlbOptions& options = {});

}  // namespace ergc::formats
