#pragma once
// Plain, protobuf-free views of the NaoTH representations KickLab reads, in log units
// (mm, mm/s, ms, rad), with their protobuf encoding and decoding (DESIGN.md §3).
// Conversion to SI/field units happens in logged_state.h, nowhere else.

#include <cstdint>
#include <string>
#include <string_view>

#include "kicklab/core/result.h"

namespace kicklab::log {

struct LogVector2 {
  double x = 0.0;
  double y = 0.0;
};

struct FrameInfo {
  static constexpr std::string_view kName = "FrameInfo";
  std::uint32_t frameNumber = 0;
  std::uint32_t timeMs = 0;  ///< ms since robot start
};

struct RobotPose {
  static constexpr std::string_view kName = "RobotPose";
  LogVector2 translation;  ///< field, mm
  double rotation = 0.0;   ///< rad
  bool valid = false;
};

struct BallModel {
  static constexpr std::string_view kName = "BallModel";
  bool valid = false;
  bool knows = false;
  LogVector2 position;         ///< robot-relative, mm
  LogVector2 speed;            ///< robot-relative, mm/s
  LogVector2 positionPreview;  ///< robot-relative, mm
};

struct WhistlePercept {
  static constexpr std::string_view kName = "WhistlePercept";
  std::uint32_t frameWhenWhistleDetected = 0;
  bool whistleDetected = false;
};

inline constexpr std::string_view kBehaviorStateCompleteName = "BehaviorStateComplete";
inline constexpr std::string_view kBehaviorStateSparseName = "BehaviorStateSparse";

/// Serialized protobuf payloads (proto2, package naothmessages).
std::string encode(const FrameInfo& value);
std::string encode(const RobotPose& value);
std::string encode(const BallModel& value);
std::string encode(const WhistlePercept& value);

/// Parses a payload; the error names only the cause (callers add file, offset and frame).
/// Unknown fields are skipped; absent fields keep their defaults.
core::Result<FrameInfo> decodeFrameInfo(std::string_view payload);
core::Result<RobotPose> decodeRobotPose(std::string_view payload);
core::Result<BallModel> decodeBallModel(std::string_view payload);
core::Result<WhistlePercept> decodeWhistlePercept(std::string_view payload);

/// Dispatch by type for LogReader::decode<T>.
template <typename T>
core::Result<T> decodeRepresentation(std::string_view payload);
template <>
core::Result<FrameInfo> decodeRepresentation<FrameInfo>(std::string_view payload);
template <>
core::Result<RobotPose> decodeRepresentation<RobotPose>(std::string_view payload);
template <>
core::Result<BallModel> decodeRepresentation<BallModel>(std::string_view payload);
template <>
core::Result<WhistlePercept> decodeRepresentation<WhistlePercept>(std::string_view payload);

}  // namespace kicklab::log
