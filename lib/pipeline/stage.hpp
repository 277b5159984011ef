// The pipeline's stages, by the one name each carries everywhere: deck key, directory,
// namespace, log tag and `--until` value (style.md section 3).
#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace tetfront {

enum class Stage { Surface, Order, Size, Seed, Front, Refine, Repair, Smooth, Write };

inline constexpr std::array<Stage, 9> kAllStages = {Stage::Surface, Stage::Order,  Stage::Size,   Stage::Seed,  Stage::Front,
                                                    Stage::Refine,  Stage::Repair, Stage::Smooth, Stage::Write};

constexpr std::string_view stage_name(Stage stage) {
  constexpr std::array<std::string_view, 9> names = {"surface", "order",  "size",   "seed",  "front",
                                                     "refine",  "repair", "smooth", "write"};
  return names[static_cast<int>(stage)];
}

constexpr std::optional<Stage> stage_from_name(std::string_view name) {
  for (Stage stage : kAllStages)
    if (stage_name(stage) == name) return stage;
  return std::nullopt;
}

}  // namespace tetfront
