#pragma once
// KickLab's names for the enum elements NaoTH robots log (DESIGN.md §3).
//
// XABSLBehaviorControl copies each registered element name verbatim into
// BehaviorStateComplete.enumerations[].elements[].name, and the robot code registers them fully
// qualified: the element "game.state._initial_" of the enumeration "game.state" (NaoTH
// GameSymbols.cpp; the underscores keep `initial` from clashing with the XABSL keyword),
// "attack.action_type.kick_short" of "attack.action_type" (StrategySymbols.cpp). KickLab names
// the same element by its last part without those underscores: "initial", "kick_short".

#include <string>
#include <string_view>

namespace kicklab::log {

/// The element's KickLab name: `element` without the enumeration's prefix ("<enumeration>."),
/// or, when it carries another qualifier, without everything up to its last '.', and without
/// the leading and trailing underscores of a reserved word ("_initial_" → "initial").
/// Bare names come back unchanged ("playing" → "playing"), so logs and databases written with
/// bare names stay readable. Never empty unless `element` is empty or only '.' and '_'.
std::string enumElementKey(std::string_view enumeration, std::string_view element);

}  // namespace kicklab::log
