// ergc: closed triangle meshes to topologically exact shape sketches and back.
// The whole public API; link ergc::ergc (CMake) or `pkg-config ergc`.
#pragma once

#include "ergc/compare.h"
#include "ergc/decode.h"
#include "ergc/embedded_sketch.h"
#include "ergc/encode.h"
#include "ergc/files.h"
#include "ergc/graph_export.h"
#include "ergc/mesh.h"
#include "ergc/mesh_io.h"
#include "ergc/node_type.h"
#include "ergc/reeb_graph.h"
#include "ergc/repair.h"
#include "ergc/sketch_info.h"
#include "ergc/status.h"
#include "ergc/topology.h"
#include "ergc/version.h"
