// libFuzzer target: .gltf files through read_scene (see ../read_target.hpp).
#include "../read_target.hpp"

POSETWEEN_READ_TARGET(".gltf")
