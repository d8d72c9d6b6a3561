// Issue 17: the app finds a game's video and logs on this machine through its media folder
// (`--media DIR`, Settings ▸ Media folder…, QSettings "media/dir"). Without it a moved game
// folder shows one line naming the missing video; with it the video and every log open.

#include <gtest/gtest.h>

#include <unistd.h>
#include <QProcess>
#include <QSettings>

#include "app_fixture.h"
#include "demo_fixture.h"
#include "kicklab/db/database.h"
#include "kicklab/pipeline/import.h"
#include "session.h"

namespace kicklab::app {
namespace {
namespace fs = std::filesystem;

// The demo game imported from one folder and then moved to `media/copy`: the stored paths are
// gone, the copy is below `media`.
struct MovedGame {
  fs::path dir, db, media;
  MovedGame() {
    dir = fs::temp_directory_path() / ("kicklab-app-media-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "media" / "copy");
    test::demoDatabase();  // generates the demo game once
    const fs::path game = fs::absolute(test::demoGameFolder());
    EXPECT_FALSE(game.empty());
    fs::create_directories(dir / "imported");
    fs::copy(game, dir / "imported" / game.filename(), fs::copy_options::recursive);
    db = dir / "k.db";
    {
      auto database = db::Database::open(db.string());
      EXPECT_TRUE(database) << database.error();
      auto imported = pipeline::importGames(dir / "imported", *database, {});
      EXPECT_TRUE(imported) << imported.error();
    }
    media = dir / "media";
    fs::rename(dir / "imported", media / "copy" / "imported");
  }
  ~MovedGame() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

TEST(Media, AMovedGameOpensThroughTheMediaFolderOnly) {
  MovedGame moved;
  {
    auto session = Session::open(moved.db.string(), "t", "default15");
    ASSERT_TRUE(session) << session.error();
    EXPECT_TRUE((*session)->videoPath().empty());
    EXPECT_NE((*session)->videoProblem().find("no media folder given"), std::string::npos)
        << (*session)->videoProblem();
    ASSERT_TRUE(test::waitFor([&] { return (*session)->hasTracks(); }));
    ASSERT_FALSE((*session)->logs().empty());
    for (const auto& l : (*session)->logs()) {
      EXPECT_EQ(l.track, nullptr);
      EXPECT_NE(l.trackError.find("game.log ("), std::string::npos) << l.trackError;
    }
  }
  auto session = Session::open(moved.db.string(), "t", "default15", moved.media.string());
  ASSERT_TRUE(session) << session.error();
  EXPECT_EQ((*session)->videoProblem(), "");
  EXPECT_EQ((*session)->videoPath().rfind(moved.media.string(), 0), 0u) << (*session)->videoPath();
  ASSERT_TRUE(test::waitFor([&] { return (*session)->hasTracks(); }));
  for (const auto& l : (*session)->logs()) {
    EXPECT_NE(l.track, nullptr) << l.trackError;
    EXPECT_EQ(l.trackError, "");
  }
}

TEST(Media, TheSettingIsUsedAndNonsenseChangesNothing) {
  MovedGame moved;
  QSettings().remove("media/dir");
  MainWindow window({});
  ASSERT_TRUE(window.openDatabase(QString::fromStdString(moved.db.string())));
  EXPECT_TRUE(window.workspace()->session().videoPath().empty());
  EXPECT_FALSE(window.setMediaFolder(QString::fromStdString((moved.dir / "nothing").string())));
  EXPECT_NE(window.lastError().indexOf("no such folder"), -1) << window.lastError().toStdString();
  EXPECT_FALSE(QSettings().contains("media/dir"));
  EXPECT_EQ(window.mediaFolder(), "");

  const QString media = QString::fromStdString(moved.media.string());
  ASSERT_TRUE(window.setMediaFolder(media));
  EXPECT_EQ(QSettings().value("media/dir").toString(), media);
  EXPECT_FALSE(window.workspace()->session().videoPath().empty());
  // A window opened later takes the folder from the setting.
  MainWindow next({});
  EXPECT_EQ(next.mediaFolder(), media);
  ASSERT_TRUE(next.openDatabase(QString::fromStdString(moved.db.string())));
  EXPECT_FALSE(next.workspace()->session().videoPath().empty());
  QSettings().remove("media/dir");
}

TEST(Media, AMediaOptionThatIsNoFolderExitsWithUsageError) {
  for (const QString& exe :
       {QStringLiteral(KICKLAB_APP_EXE), QStringLiteral(KICKLAB_SCRIPTED_EXE)}) {
    QProcess p;
    auto env = QProcessEnvironment::systemEnvironment();
    env.insert("QT_QPA_PLATFORM", "offscreen");
    p.setProcessEnvironment(env);
    p.start(exe, {"--media", "/nonexistent/kicklab-media"});
    ASSERT_TRUE(p.waitForFinished(30000));
    EXPECT_EQ(p.exitCode(), 2);
    const QString err = QString::fromUtf8(p.readAllStandardError());
    EXPECT_TRUE(err.contains("kicklab: --media /nonexistent/kicklab-media: no such folder\n"))
        << err.toStdString();
  }
}

}  // namespace
}  // namespace kicklab::app
