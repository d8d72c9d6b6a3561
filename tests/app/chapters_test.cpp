// Issue 12: the player on a game whose video was recorded as two GoPro chapter files: one clock
// over both (frame count, duration, the timeline's cut mark), exact frames when stepping across
// the cut, and the cursor at the cut's time showing the second chapter's first frame.

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "app_fixture.h"
#include "kicklab/config/presets.h"
#include "kicklab/demo/demo_game.h"
#include "kicklab/pipeline/import.h"
#include "kicklab/video/frame_reader.h"
#include "time_cursor.h"
#include "timeline_view.h"
#include "video_view.h"

namespace fs = std::filesystem;

namespace kicklab::app::test {
namespace {

// The app tests' demo game (seed 7, 0.5 min) at 320x180 with its video as two chapters, made
// once per build tree.
fs::path chapteredDemoFolder() {
  const fs::path dir = fs::path(KICKLAB_BINARY_DIR) / "tests" / "app" / "demo-s7-0.5min-ch2";
  if (fs::exists(dir / "complete")) return dir;
  fs::remove_all(dir);
  fs::create_directories(dir);
  auto home = config::loadPreset("rc15");
  auto away = config::loadPreset("legacy");
  if (!home || !away) return {};
  demo::DemoGameSpec spec{"RC15-demo-half1", "new", *home, *away, 7, 0.5};
  demo::DemoVideoSettings video;
  video.width = 320;
  video.height = 180;
  video.chapters = 2;
  if (auto s = demo::generateDemoGame(spec, video, dir, {}); !s) {
    ADD_FAILURE() << "demo: " << s.error();
    return {};
  }
  std::ofstream(dir / "complete") << "ok\n";
  return dir;
}

class ChapteredPlayer : public ::testing::Test {
 protected:
  void SetUp() override {
    const fs::path demo = chapteredDemoFolder();
    ASSERT_FALSE(demo.empty());
    dir_ = fs::temp_directory_path() / ("kicklab-app-chapters-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const std::string dbPath = (dir_ / "demo.db").string();
    {
      auto db = db::Database::open(dbPath);
      ASSERT_TRUE(db) << db.error();
      auto imported = pipeline::importGames(demo, *db, {"new", "", {}, 0, {}});
      ASSERT_TRUE(imported) << imported.error();
      ASSERT_EQ(imported->videos, 1);
    }
    WindowOptions o;
    o.annotator = "tester";
    window_ = std::make_unique<MainWindow>(o);
    window_->show();
    ASSERT_TRUE(window_->openDatabase(QString::fromStdString(dbPath)))
        << window_->lastError().toStdString();
    QApplication::setActiveWindow(window_.get());
    ASSERT_TRUE(QTest::qWaitForWindowActive(window_.get()));
    ASSERT_TRUE(waitFor([this] { return w().session().hasTracks(); }));
    ASSERT_TRUE(settle());
  }
  void TearDown() override {
    window_.reset();
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  Workspace& w() { return *window_->workspace(); }
  bool settle() {
    return waitFor([this] {
      return w().video().isOpen() && w().video().settled() && !w().video().current().image.isNull();
    });
  }
  void key(Qt::Key k) { QTest::keyClick(window_.get(), k); }

  fs::path dir_;
  std::unique_ptr<MainWindow> window_;
};

TEST_F(ChapteredPlayer, OneClockAndExactFramesAcrossTheCut) {
  ASSERT_EQ(w().session().videoChapters().size(), 2u);
  const video::Recording& recording = w().video().source().recording;
  ASSERT_EQ(recording.chapterCount(), 2);
  auto reader = video::FrameReader::openChapters(w().session().videoChapters());
  ASSERT_TRUE(reader) << reader.error();
  EXPECT_EQ(recording.frameCount(), reader->frameCount());
  const std::int64_t cut = recording.chapters()[1].firstFrame;
  ASSERT_GT(cut, 3);
  ASSERT_EQ(w().timeline()->chapterCuts().size(), 1u);
  EXPECT_DOUBLE_EQ(w().timeline()->chapterCuts()[0], recording.timeOf(cut));

  const auto expectFrame = [&](std::int64_t n) {
    ASSERT_TRUE(settle());
    ASSERT_EQ(w().video().current().number, n);
    auto f = reader->frame(n);
    ASSERT_TRUE(f) << f.error();
    EXPECT_EQ(w().video().current().image.convertToFormat(QImage::Format_RGB888),
              toImage(*f).copy())
        << "frame " << n;
  };
  w().video().pause();
  w().cursor().setTime(recording.timeOf(cut - 2));
  expectFrame(cut - 2);
  for (std::int64_t n = cut - 1; n <= cut + 2; ++n) {
    key(Qt::Key_Right);
    expectFrame(n);
  }
  for (std::int64_t n = cut + 1; n >= cut - 2; --n) {
    key(Qt::Key_Left);
    expectFrame(n);
  }
  // The cursor exactly at the cut shows the second chapter's first frame.
  w().cursor().setTime(recording.timeOf(cut));
  expectFrame(cut);
}

}  // namespace
}  // namespace kicklab::app::test
