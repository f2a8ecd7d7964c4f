#pragma once
// The scene handle, shared by abi_scene.cpp (made, read) and abi_plan.cpp (planned).

#include <cstdint>
#include <string>
#include <vector>

#include <posetween/scene/types.hpp>

struct pt_scene {
  posetween::scene::scene_data s;
  std::vector<std::int64_t> parents;  ///< each part's parent part, -1 for none
  std::string name;                   ///< what messages call it
  std::string json;                   ///< made once: {"warnings": [...]}
};
