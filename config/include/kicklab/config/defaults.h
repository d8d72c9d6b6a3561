#pragma once
// The names KickLab uses when the user names none: one place for every default data file.

namespace kicklab::config {

/// Decision preset (data/presets/NAME.json) of `decide`, `run` and the app's field view: the
/// RoboCup 2015 kick selection of the thesis.
inline constexpr const char* kDefaultPreset = "rc15";
/// The preset of the behaviour before the thesis (gradient following): the demo's opponent and
/// its "old" group.
inline constexpr const char* kBaselinePreset = "legacy";
/// Field geometry (data/fields/NAME.json): the SPL field of 2015, the thesis' games.
inline constexpr const char* kDefaultField = "spl2015";
/// Label scheme (data/label_schemes/NAME.json): the thesis' 15 labels (DESIGN.md §6).
inline constexpr const char* kDefaultLabelScheme = "default15";
/// The suggestion rules of `replay suggest` (data/suggestion_rules.json).
inline constexpr const char* kDefaultSuggestionRules = "suggestion_rules";

}  // namespace kicklab::config
