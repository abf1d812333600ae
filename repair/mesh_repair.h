// The repair behind ergc::repair_mesh (include/ergc/repair.h, where its
// contract is): CGAL's polygon-soup repair and hole filling.
#pragma once

#include "ergc/repair.h"

namespace ergc::repair {

Expected<Mesh> repair_mesh(const Mesh& mesh, RepairReport* report = nullptr);

}  // namespace ergc::repair
