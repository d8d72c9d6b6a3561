#include "kicklab/pipeline/sync_model.h"

#include <gtest/gtest.h>

#include "kicklab/core/rng.h"
#include "kicklab/pipeline/sync.h"

namespace kicklab::pipeline {

TEST(FitSync, OneAnchorFixesTheOffset) {
  auto r = fitSync({{100.0, 30.0, "manual"}});
  ASSERT_TRUE(r) << r.error();
  EXPECT_DOUBLE_EQ(r->offset, -70.0);
  EXPECT_DOUBLE_EQ(r->drift, 0.0);
}

TEST(FitSync, TwoDistantAnchorsFixOffsetAndDrift) {
  const double drift = 30e-6, offset = -12.5;
  auto r = fitSync({{20.0, (1 + drift) * 20.0 + offset, "manual"},
                    {620.0, (1 + drift) * 620.0 + offset, "manual"}});
  ASSERT_TRUE(r) << r.error();
  EXPECT_NEAR(r->drift, drift, 1e-9);
  EXPECT_NEAR(r->offset, offset, 1e-6);
  EXPECT_NEAR(r->toLog(r->toVideo(123.0)), 123.0, 1e-9);
}

TEST(FitSync, RejectsAnOutlierAndReportsItsResidual) {
  std::vector<SyncAnchor> a;
  for (double t : {10.0, 100.0, 200.0, 300.0}) a.push_back({t, t - 5.0, "whistle"});
  a.push_back({150.0, 150.0 - 5.0 + 15.0, "gc:playing"});  // robot learned PLAYING 15 s late
  auto r = fitSync(a);
  ASSERT_TRUE(r) << r.error();
  EXPECT_NEAR(r->offset, -5.0, 1e-9);
  EXPECT_FALSE(r->anchors.back().used);
  EXPECT_NEAR(r->anchors.back().residual, 15.0, 1e-6);
  EXPECT_NEAR(r->rms, 0.0, 1e-9);
}

TEST(SyncAnchors, JsonRoundTripAndBadEntries) {
  std::vector<SyncAnchor> a;
  for (double t : {10.0, 100.0, 200.0}) a.push_back({t, t - 5.0, "whistle", 4.0});
  a.push_back({150.0, 160.0, "gc:playing~state:playing", 1.0});
  auto r = fitSync(a);
  ASSERT_TRUE(r) << r.error();
  const auto back = anchorsFromJson(anchorsToJson(*r));
  ASSERT_EQ(back.size(), r->anchors.size());
  for (size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(back[i].kind, r->anchors[i].kind);
    EXPECT_DOUBLE_EQ(back[i].logTime, r->anchors[i].logTime);
    EXPECT_DOUBLE_EQ(back[i].videoTime, r->anchors[i].videoTime);
    EXPECT_NEAR(back[i].residual, r->anchors[i].residual, 1e-12);
    EXPECT_DOUBLE_EQ(back[i].weight, r->anchors[i].weight);
    EXPECT_EQ(back[i].used, r->anchors[i].used);
  }
  EXPECT_FALSE(back.back().used);
  EXPECT_TRUE(anchorsFromJson("").empty());
  EXPECT_TRUE(anchorsFromJson("{\"kind\": \"whistle\"}").empty());
  const auto some = anchorsFromJson(
      R"([{"kind": "whistle", "log_s": 1, "video_s": 2}, {"kind": "whistle", "log_s": "x"}, 7])");
  ASSERT_EQ(some.size(), 1u);
  EXPECT_DOUBLE_EQ(some[0].videoTime, 2.0);
  EXPECT_TRUE(some[0].used);
}

TEST(FitSync, NoAnchorsIsAnError) {
  const auto r = fitSync({});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("no anchors"), std::string::npos);
}

TEST(AutoSync, PairsWhistlesByVotingAndIgnoresUnmatchedOnes) {
  const double drift = -25e-6, offset = -1234.0;
  const auto toVideo = [&](double l) { return (1 + drift) * l + offset; };
  std::vector<LogMoment> log;
  std::vector<VideoMoment> video{{3.0, "whistle", 0.4}};  // a whistle no robot heard
  core::Rng rng(1);
  for (double t : {1250.0, 1400.0, 1650.0, 1840.0}) {
    log.push_back({t + 0.05 + rng.uniform(0, 0.033), "whistle"});
    video.push_back({toVideo(t), "whistle", 1.0});
  }
  log.push_back({1250.2 + 15.0, "state:playing"});  // delayed by the GameController
  video.push_back({toVideo(1250.0), "gc:playing", 1.0});
  auto r = autoSync(log, video);
  ASSERT_TRUE(r) << r.error();
  EXPECT_EQ(r->method, "auto");
  // Judged where it matters: the mapping over the logged span is within one video frame.
  for (double t : {1250.0, 1500.0, 1840.0}) EXPECT_NEAR(r->toVideo(t), toVideo(t), 0.033);
  EXPECT_NEAR(r->drift, drift, 100e-6);
  EXPECT_EQ(r->anchors.size(), 4u);  // the delayed PLAYING finds no GameController partner
}

TEST(AutoSync, FallsBackToVideoStartAtReady) {
  auto r = autoSync({{500.0, "state:ready"}}, {});
  ASSERT_TRUE(r) << r.error();
  EXPECT_EQ(r->method, "video-start");
  EXPECT_DOUBLE_EQ(r->offset, -500.0);
}

TEST(AutoSync, TooLittleToSyncSaysSo) {
  const auto r = autoSync({{5.0, "whistle"}}, {});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("too little to sync"), std::string::npos);
}

}  // namespace kicklab::pipeline
