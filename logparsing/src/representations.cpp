#include "kicklab/log/representations.h"

#include "representations.pb.h"

namespace kicklab::log {
using core::Error;

namespace {

void setVector(naothmessages::DoubleVector2* out, const LogVector2& v) {
  out->set_x(v.x);
  out->set_y(v.y);
}

LogVector2 getVector(const naothmessages::DoubleVector2& v) {
  return {v.x(), v.y()};
}

template <typename Message>
bool parse(Message& message, std::string_view payload) {
  return payload.size() <= static_cast<std::size_t>(INT32_MAX) &&
         message.ParseFromArray(payload.data(), static_cast<int>(payload.size()));
}

Error undecodable(std::string_view name, std::size_t size) {
  return Error{"cannot decode " + std::string(name) + " payload (" + std::to_string(size) +
               " bytes)"};
}

}  // namespace

std::string encode(const FrameInfo& value) {
  naothmessages::FrameInfo m;
  m.set_framenumber(value.frameNumber);
  m.set_time(value.timeMs);
  return m.SerializeAsString();
}

std::string encode(const RobotPose& value) {
  naothmessages::RobotPose m;
  setVector(m.mutable_pose()->mutable_translation(), value.translation);
  m.mutable_pose()->set_rotation(value.rotation);
  m.set_isvalid(value.valid);
  return m.SerializeAsString();
}

std::string encode(const BallModel& value) {
  naothmessages::BallModel m;
  m.set_valid(value.valid);
  m.set_knows(value.knows);
  setVector(m.mutable_position(), value.position);
  setVector(m.mutable_speed(), value.speed);
  setVector(m.mutable_positionpreview(), value.positionPreview);
  return m.SerializeAsString();
}

std::string encode(const WhistlePercept& value) {
  naothmessages::WhistlePercept m;
  m.set_framewhenwhistledetected(value.frameWhenWhistleDetected);
  m.set_whistledetected(value.whistleDetected);
  return m.SerializeAsString();
}

core::Result<FrameInfo> decodeFrameInfo(std::string_view payload) {
  naothmessages::FrameInfo m;
  if (!parse(m, payload)) return undecodable(FrameInfo::kName, payload.size());
  return FrameInfo{m.framenumber(), m.time()};
}

core::Result<RobotPose> decodeRobotPose(std::string_view payload) {
  naothmessages::RobotPose m;
  if (!parse(m, payload)) return undecodable(RobotPose::kName, payload.size());
  RobotPose r;
  r.translation = getVector(m.pose().translation());
  r.rotation = m.pose().rotation();
  r.valid = m.isvalid();
  return r;
}

core::Result<BallModel> decodeBallModel(std::string_view payload) {
  naothmessages::BallModel m;
  if (!parse(m, payload)) return undecodable(BallModel::kName, payload.size());
  BallModel b;
  b.valid = m.valid();
  b.knows = m.knows();
  b.position = getVector(m.position());
  b.speed = getVector(m.speed());
  b.positionPreview = getVector(m.positionpreview());
  return b;
}

core::Result<WhistlePercept> decodeWhistlePercept(std::string_view payload) {
  naothmessages::WhistlePercept m;
  if (!parse(m, payload)) return undecodable(WhistlePercept::kName, payload.size());
  return WhistlePercept{m.framewhenwhistledetected(), m.whistledetected()};
}

template <>
core::Result<FrameInfo> decodeRepresentation<FrameInfo>(std::string_view payload) {
  return decodeFrameInfo(payload);
}
template <>
core::Result<RobotPose> decodeRepresentation<RobotPose>(std::string_view payload) {
  return decodeRobotPose(payload);
}
template <>
core::Result<BallModel> decodeRepresentation<BallModel>(std::string_view payload) {
  return decodeBallModel(payload);
}
template <>
core::Result<WhistlePercept> decodeRepresentation<WhistlePercept>(std::string_view payload) {
  return decodeWhistlePercept(payload);
}

}  // namespace kicklab::log
