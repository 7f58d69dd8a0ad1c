// A scene for effect unit tests: water (and, when given, more materials) in a 2 m box with one far wall, so that an
// effect can be created and applied to hand-placed particles. `effects` is the TOML list's content,
// `extra_materials` TOML lines appended after [materials.water].
#pragma once

#include <fmt/format.h>

#include <string>

#include "scene/scene.hpp"

namespace mpsv::test {

inline Scene unitScene(const std::string& name, const std::string& effects, const std::string& extra_materials = "") {
  return parseScene(fmt::format(R"([scene]
name = "{0}"
effects = [{1}]
[physics]
gravity = [0.0, -9.81]
[materials.water]
density = 1000.0
viscosity = 1.0e-6
{2}
[domain]
min = [-1.0, -1.0]
max = [1.0, 1.0]
[[walls]]
name = "far"
points = [[-1.0, 1.0], [-1.0, -1.0]]
[[pools]]
name = "water"
x_min = -0.5
x_max = 0.5
level = 0.5
[mps]
l0 = 0.005
[foam]
cell = 0.005
[time]
end = 1.0
output = 0.1
[probes]
bed = [[-1.0, -1.0], [1.0, -1.0]]
)",
                                name, effects, extra_materials),
                    name + "_test.toml");
}

}  // namespace mpsv::test
