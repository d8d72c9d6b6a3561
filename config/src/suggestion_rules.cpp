#include "kicklab/config/suggestion_rules.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "json_fields.h"
#include "kicklab/config/data_dir.h"
#include "kicklab/log/naoth_conventions.h"

namespace kicklab::config {
namespace {

namespace fs = std::filesystem;
namespace jf = json_fields;
using core::Error;

// A motion id name of NaoTH's motion.type enumeration, in the 2015 or the 2019 numbering.
bool knownMotion(const std::string& motion) {
  for (const log::LogStyle style : {log::LogStyle::Naoth2015, log::LogStyle::Naoth2019})
    for (const auto& e : log::motionTypeEnumeration(style).elements)
      if (e.name == log::motionTypeElement(motion)) return true;
  return false;
}
using nlohmann::json;

// Member `key` of the section at `path`: a finite number in [lo, hi], `fallback` when absent.
double bounded(const json& section, const char* key, const std::string& path, double fallback,
               double lo, double hi) {
  const double v = jf::optional(section, key, path, fallback, jf::number);
  if (v < lo || v > hi) {
    std::ostringstream o;
    o << "must be in [" << lo << ", " << hi << "], not " << v;
    jf::fail(jf::keyPath(path, key), o.str());
  }
  return v;
}

// The object member `key` (an empty object when absent) with only `known` keys.
const json& section(const json& root, const char* key, std::initializer_list<const char*> known) {
  static const json kEmpty = json::object();
  const auto it = root.find(key);
  if (it == root.end()) return kEmpty;
  if (!it->is_object()) jf::fail(key, "not an object (" + jf::shown(*it) + ")");
  if (auto e = jf::unknownKey(*it, known, key); !e.empty()) throw jf::JsonFieldError(e);
  return *it;
}

// Section "calibration" (written by `replay calibrate`).
SuggestionCalibration parseCalibration(const json& c) {
  SuggestionCalibration out;
  if (!c.is_object()) jf::fail("calibration", "not an object (" + jf::shown(c) + ")");
  if (auto e =
          jf::unknownKey(c, {"source", "unknown_below", "min_events", "entries"}, "calibration");
      !e.empty())
    throw jf::JsonFieldError(e);
  out.unknownBelow = bounded(c, "unknown_below", "calibration", out.unknownBelow, 0, 1);
  out.minEvents = static_cast<int>(bounded(c, "min_events", "calibration", out.minEvents, 1, 1e6));
  if (const auto it = c.find("source"); it != c.end()) {
    if (!it->is_array()) jf::fail("calibration.source", "not an array (" + jf::shown(*it) + ")");
    for (std::size_t i = 0; i < it->size(); ++i)
      out.source.push_back(jf::string((*it)[i], "calibration.source[" + std::to_string(i) + "]"));
  }
  const auto entries = c.find("entries");
  if (entries == c.end()) jf::fail("calibration.entries", "missing");
  if (!entries->is_array())
    jf::fail("calibration.entries", "not an array (" + jf::shown(*entries) + ")");
  const auto& labels = suggestionLabels();
  for (std::size_t i = 0; i < entries->size(); ++i) {
    const std::string where = "calibration.entries[" + std::to_string(i) + "]";
    const json& e = (*entries)[i];
    if (!e.is_object()) jf::fail(where, "not an object (" + jf::shown(e) + ")");
    if (auto u = jf::unknownKey(
            e, {"label", "value", "raw", "events", "agreed", "confidence", "pooled"}, where);
        !u.empty())
      throw jf::JsonFieldError(u);
    SuggestionCalibration::Entry x;
    x.label = jf::required(e, "label", where, jf::string);
    if (std::find(labels.begin(), labels.end(), x.label) == labels.end())
      jf::fail(where + ".label", "unknown label '" + x.label + "'");
    const std::string value = jf::required(e, "value", where, jf::string);
    if (value != "yes" && value != "no")
      jf::fail(where + ".value", "must be yes or no, not '" + value + "'");
    x.yes = value == "yes";
    const auto raw = e.find("raw");
    if (raw == e.end()) jf::fail(where + ".raw", "missing");
    if (raw->is_string()) {
      if (raw->get<std::string>() != "other")
        jf::fail(where + ".raw", "must be a confidence or \"other\" (" + jf::shown(*raw) + ")");
      x.raw = -1.0;
    } else {
      x.raw = bounded(e, "raw", where, 0, 0, 1);
    }
    x.events = jf::required(e, "events", where, jf::integer);
    x.agreed = jf::required(e, "agreed", where, jf::integer);
    if (x.events < 1) jf::fail(where + ".events", "must be at least 1");
    if (x.agreed < 0 || x.agreed > x.events) jf::fail(where + ".agreed", "must be in [0, events]");
    x.confidence = bounded(e, "confidence", where, 0, 0, 1);
    if (!e.contains("confidence")) jf::fail(where + ".confidence", "missing");
    if (const auto p = e.find("pooled"); p != e.end()) {
      if (!p->is_boolean())
        jf::fail(where + ".pooled", "not true or false (" + jf::shown(*p) + ")");
      x.pooled = p->get<bool>();
    }
    for (const auto& y : out.entries)
      if (y.label == x.label && y.yes == x.yes && std::abs(y.raw - x.raw) < 5e-5)
        jf::fail(where,
                 "a second entry for " + x.label + " " + value + " at raw " + jf::shown(*raw));
    out.entries.push_back(std::move(x));
  }
  return out;
}

}  // namespace

const std::vector<std::string>& suggestionLabels() {
  static const std::vector<std::string> keys = {
      "badView", "nokick", "delocalized", "noBall",        "moved",
      "touch",   "pushed", "fall",        "balldirection", "oppgoal",
      "sideOut", "ownOut", "oppOut",      "ballToOwnGoal", "ballToOppGoal"};
  return keys;
}

const SuggestionCalibration::Entry* SuggestionCalibration::find(const std::string& label, bool yes,
                                                                double raw) const {
  const Entry* other = nullptr;
  for (const Entry& e : entries) {
    if (e.label != label || e.yes != yes) continue;
    if (e.raw < 0)
      other = &e;
    else if (std::abs(e.raw - raw) < 5e-5)
      return &e;
  }
  return other;
}

core::Result<SuggestionRules> parseSuggestionRules(const std::string& text,
                                                   const std::string& source) {
  try {
    const json j = json::parse(jf::withoutBom(text));
    if (!j.is_object()) return Error{source + ": suggestion rules must be a JSON object"};
    if (auto e = jf::unknownKey(
            j,
            {"format", "version", "name", "description", "confident_from", "fresh_ball_age_s",
             "before_kick_s", "noBall", "delocalized", "fall", "nokick", "moved", "touch",
             "balldirection", "toward_goal", "game_controller", "calibration"},
            source);
        !e.empty())
      return Error{e};
    const std::string format = jf::required(j, "format", "", jf::string);
    if (format != "kicklab-suggestion-rules")
      return Error{source + ": format: '" + format + "' is not kicklab-suggestion-rules"};
    SuggestionRules r;
    r.version = jf::required(j, "version", "", jf::integer);
    if (r.version != 1)
      return Error{source + ": version: " + std::to_string(r.version) +
                   " is not supported (this KickLab reads version 1)"};
    r.name = jf::optional(j, "name", "", fs::path(source).stem().string(), jf::string);
    r.description = jf::optional(j, "description", "", std::string(), jf::string);
    r.confidentFrom = bounded(j, "confident_from", "", r.confidentFrom, 0, 1);
    r.freshBallAge = bounded(j, "fresh_ball_age_s", "", r.freshBallAge, 0, 10);
    r.beforeKickS = bounded(j, "before_kick_s", "", r.beforeKickS, 0.05, 10);

    const json& nb = section(
        j, "noBall",
        {"lost_age_s", "near_m", "seen_now_s", "teammates_off_m", "teammates_on_m", "kick_spot_m"});
    r.noBall.lostAge = bounded(nb, "lost_age_s", "noBall", r.noBall.lostAge, 0, 60);
    r.noBall.nearM = bounded(nb, "near_m", "noBall", r.noBall.nearM, 0, 10);
    r.noBall.seenNowS = bounded(nb, "seen_now_s", "noBall", r.noBall.seenNowS, 0, 10);
    r.noBall.teammatesOffM =
        bounded(nb, "teammates_off_m", "noBall", r.noBall.teammatesOffM, 0, 20);
    r.noBall.teammatesOnM = bounded(nb, "teammates_on_m", "noBall", r.noBall.teammatesOnM, 0, 20);
    r.noBall.kickSpotM = bounded(nb, "kick_spot_m", "noBall", r.noBall.kickSpotM, 0, 1);
    if (r.noBall.teammatesOnM > r.noBall.teammatesOffM)
      return Error{source + ": noBall.teammates_on_m must not exceed noBall.teammates_off_m"};

    const json& dl =
        section(j, "delocalized", {"window_s", "disagree_m", "agree_m", "min_teammates"});
    r.delocalized.windowS = bounded(dl, "window_s", "delocalized", r.delocalized.windowS, 0, 10);
    r.delocalized.disagreeM =
        bounded(dl, "disagree_m", "delocalized", r.delocalized.disagreeM, 0, 20);
    r.delocalized.agreeM = bounded(dl, "agree_m", "delocalized", r.delocalized.agreeM, 0, 20);
    r.delocalized.minTeammates = static_cast<int>(
        bounded(dl, "min_teammates", "delocalized", r.delocalized.minTeammates, 1, 10));
    if (r.delocalized.agreeM > r.delocalized.disagreeM)
      return Error{source + ": delocalized.agree_m must not exceed delocalized.disagree_m"};

    const json& fa = section(j, "fall", {"after_s"});
    r.fall.afterS = bounded(fa, "after_s", "fall", r.fall.afterS, 0, 60);

    const json& nk = section(j, "nokick", {"kick_motions"});
    if (const auto it = nk.find("kick_motions"); it != nk.end()) {
      if (!it->is_array()) jf::fail("nokick.kick_motions", "not an array (" + jf::shown(*it) + ")");
      for (std::size_t i = 0; i < it->size(); ++i) {
        const std::string where = "nokick.kick_motions[" + std::to_string(i) + "]";
        const std::string motion = jf::string((*it)[i], where);
        // A misspelled motion would match no logged state and turn every nokick into yes.
        if (!knownMotion(motion))
          jf::fail(where, "unknown motion '" + motion +
                              "' (NaoTH's motion.type names, e.g. stand, walk, kick, "
                              "stand_up_from_front)");
        r.nokick.kickMotions.push_back(motion);
      }
    }

    const json& mv = section(
        j, "moved",
        {"early_from_s", "early_to_s", "settle_from_s", "settle_to_s", "moved_m", "still_m"});
    r.moved.earlyFromS = bounded(mv, "early_from_s", "moved", r.moved.earlyFromS, 0, 60);
    r.moved.earlyToS = bounded(mv, "early_to_s", "moved", r.moved.earlyToS, 0, 60);
    if (r.moved.earlyFromS >= r.moved.earlyToS)
      return Error{source + ": moved.early_from_s must be less than moved.early_to_s"};
    r.moved.settleFromS = bounded(mv, "settle_from_s", "moved", r.moved.settleFromS, 0, 60);
    r.moved.settleToS = bounded(mv, "settle_to_s", "moved", r.moved.settleToS, 0, 60);
    r.moved.movedM = bounded(mv, "moved_m", "moved", r.moved.movedM, 0, 20);
    r.moved.stillM = bounded(mv, "still_m", "moved", r.moved.stillM, 0, 20);
    if (r.moved.settleFromS >= r.moved.settleToS)
      return Error{source + ": moved.settle_from_s must be less than moved.settle_to_s"};
    if (r.moved.stillM > r.moved.movedM)
      return Error{source + ": moved.still_m must not exceed moved.moved_m"};

    const json& to = section(j, "touch", {"moving_m"});
    r.touch.movingM = bounded(to, "moving_m", "touch", r.touch.movingM, 0, 20);

    const json& bd = section(j, "balldirection", {"within_deg", "beyond_deg"});
    r.direction.withinDeg =
        bounded(bd, "within_deg", "balldirection", r.direction.withinDeg, 0, 180);
    r.direction.beyondDeg =
        bounded(bd, "beyond_deg", "balldirection", r.direction.beyondDeg, 0, 180);
    if (r.direction.withinDeg > r.direction.beyondDeg)
      return Error{source + ": balldirection.within_deg must not exceed balldirection.beyond_deg"};

    const json& tg = section(j, "toward_goal", {"closer_m", "margin_m"});
    r.towardGoal.closerM = bounded(tg, "closer_m", "toward_goal", r.towardGoal.closerM, 0, 20);
    r.towardGoal.marginM = bounded(tg, "margin_m", "toward_goal", r.towardGoal.marginM, 0, 20);

    const json& gc = section(
        j, "game_controller",
        {"window_s", "pushed_before_s", "pushed_after_s", "rest_bin_s", "rest_m", "moved_again_m"});
    r.gameController.windowS =
        bounded(gc, "window_s", "game_controller", r.gameController.windowS, 0, 120);
    r.gameController.pushedBeforeS =
        bounded(gc, "pushed_before_s", "game_controller", r.gameController.pushedBeforeS, 0, 60);
    r.gameController.pushedAfterS =
        bounded(gc, "pushed_after_s", "game_controller", r.gameController.pushedAfterS, 0, 60);
    r.gameController.restBinS =
        bounded(gc, "rest_bin_s", "game_controller", r.gameController.restBinS, 0.1, 10);
    r.gameController.restM = bounded(gc, "rest_m", "game_controller", r.gameController.restM, 0, 5);
    r.gameController.movedAgainM =
        bounded(gc, "moved_again_m", "game_controller", r.gameController.movedAgainM, 0, 20);
    if (r.gameController.restM > r.gameController.movedAgainM)
      return Error{source +
                   ": game_controller.rest_m must not exceed game_controller.moved_again_m"};
    if (const auto it = j.find("calibration"); it != j.end()) r.calibration = parseCalibration(*it);
    return r;
  } catch (const jf::JsonFieldError& e) {
    return Error{source + ": " + e.what()};
  } catch (const json::exception& e) {
    return Error{source + ": " + e.what()};
  }
}

std::string suggestionRulesPath(const std::string& nameOrPath) {
  return (nameOrPath.find('/') != std::string::npos || nameOrPath.ends_with(".json")
              ? fs::path(nameOrPath)
              : dataDir() / (nameOrPath + ".json"))
      .string();
}

core::Result<SuggestionRules> loadSuggestionRules(const std::string& nameOrPath) {
  const fs::path path = suggestionRulesPath(nameOrPath);
  auto text = jf::readText(path, "rules file");
  if (!text) return Error{text.error()};
  return parseSuggestionRules(*text, path.string());
}

}  // namespace kicklab::config
