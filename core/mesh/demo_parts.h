// Built-in demo parts modelled at real size after the paper's three test objects.
#pragma once

#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/mesh/mesh.h"

namespace specscan::core {

/// Names reachable as `demo:<name>`: "mirror", "mouse", "bottle", "ycb-bottle".
std::vector<std::string> demoPartNames();

/// True when `source` starts with "demo:".
bool isDemoSource(const std::string& source);

/// Car side-mirror housing, about 200 x 120 x 80 mm: a smooth convex shell on a flat mounting face (z = 0).
/// `resolution` = segments around the rim (>= 16); rings scale with it. Watertight, outward normals, metres.
Mesh makeMirrorHousing(int resolution = 96);

/// Computer mouse shell, about 110 x 60 x 35 mm, flat bottom at z = 0, highest towards the back.
Mesh makeMouseShell(int resolution = 96);

/// Bottle of about 70 mm diameter and 250 mm height with shoulder and neck, standing on z = 0.
Mesh makeBottle(int resolution = 96);

/// Builds a generated demo part by name ("mirror", "mouse", "bottle"); resolution 0 = default.
/// kNotFound for an unknown name, kInvalidArgument for a resolution below 16 or above 1024.
Result<Mesh> makeGeneratedDemoPart(const std::string& name, int resolution);

}  // namespace specscan::core
