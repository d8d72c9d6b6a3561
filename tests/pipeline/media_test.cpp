// Issue 17: MediaLocator finds a stored media file at its stored path, else below a media
// folder by size and content hash, hashing only the files of that size; a file of the same size
// but other content is never taken, and a miss is one line naming the file, size and folder.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "kicklab/base/content_hash.h"
#include "kicklab/pipeline/import.h"
#include "kicklab/pipeline/media.h"

namespace kicklab::pipeline {
namespace {

namespace fs = std::filesystem;

class Media : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("kicklab-media-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
             "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  fs::path write(const fs::path& relative, const std::string& bytes) {
    const fs::path p = root_ / relative;
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }

  // The reference import would store for `file`.
  static MediaRef refOf(const fs::path& file) {
    auto hash = fileFingerprint(file);
    EXPECT_TRUE(hash) << hash.error();
    return {file.string(), static_cast<std::int64_t>(fs::file_size(file)), *hash};
  }

  fs::path root_;
};

TEST_F(Media, StoredPathIsTakenWhenItHoldsTheFile) {
  const fs::path log = write("game/game_logs/a/game.log", "robot log bytes");
  MediaLocator stored;
  auto found = stored.locate(refOf(log));
  ASSERT_TRUE(found) << found.error();
  EXPECT_EQ(*found, log.string());
}

TEST_F(Media, MovedFileIsFoundBelowTheMediaFolderBySizeAndHash) {
  const fs::path log = write("old/game/game_logs/a/game.log", "robot log bytes");
  const MediaRef ref = refOf(log);
  fs::create_directories(root_ / "media/copies");
  fs::rename(root_ / "old/game", root_ / "media/copies/game");
  auto media = MediaLocator::open(root_ / "media");
  ASSERT_TRUE(media) << media.error();
  auto found = media->locate(ref);
  ASSERT_TRUE(found) << found.error();
  EXPECT_EQ(fs::path(*found), root_ / "media/copies/game/game_logs/a/game.log");
}

TEST_F(Media, SameSizeOtherContentIsNotTaken) {
  const fs::path log = write("old/game.log", "robot log bytes");
  const MediaRef ref = refOf(log);
  fs::remove(log);
  write("media/game/game.log", "robot log BYTES");  // same size, other content
  auto media = MediaLocator::open(root_ / "media");
  ASSERT_TRUE(media);
  auto found = media->locate(ref);
  ASSERT_FALSE(found);
  const std::string& e = found.error();
  EXPECT_NE(e.find("game.log (15 bytes"), std::string::npos) << e;
  EXPECT_NE(e.find((root_ / "media").string()), std::string::npos) << e;
  EXPECT_NE(e.find("1 file(s) of that size but other content"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;

  // Under another name, the right content is found past the impostor (by a new locator: one
  // lists its folder once).
  write("media/elsewhere/renamed.log", "robot log bytes");
  media = MediaLocator::open(root_ / "media");
  ASSERT_TRUE(media);
  found = media->locate(ref);
  ASSERT_TRUE(found) << found.error();
  EXPECT_EQ(fs::path(*found), root_ / "media/elsewhere/renamed.log");
}

TEST_F(Media, OnlyFilesOfTheStoredSizeAreHashed) {
  const fs::path video = write("old/half1.mp4", std::string(4096, 'v'));
  const MediaRef ref = refOf(video);
  fs::remove(video);
  for (int i = 0; i < 20; ++i)
    write("media/other/clip" + std::to_string(i) + ".mp4", std::string(1000 + i, 'x'));
  write("media/game/videos/half1.mp4", std::string(4096, 'v'));
  auto media = MediaLocator::open(root_ / "media");
  ASSERT_TRUE(media);
  auto found = media->locate(ref);
  ASSERT_TRUE(found) << found.error();
  EXPECT_EQ(media->hashedFiles(), 1);
}

TEST_F(Media, StoredPathWithOtherContentFallsBackToTheMediaFolder) {
  const fs::path log = write("old/game.log", "first recording");
  const MediaRef ref = refOf(log);
  write("old/game.log", "other recording");  // rewritten in place, same size
  write("media/game.log", "first recording");
  MediaLocator stored;
  auto miss = stored.locate(ref);
  ASSERT_FALSE(miss);
  EXPECT_NE(miss.error().find("has other content"), std::string::npos) << miss.error();
  EXPECT_NE(miss.error().find("give --media DIR"), std::string::npos) << miss.error();
  auto media = MediaLocator::open(root_ / "media");
  ASSERT_TRUE(media);
  auto found = media->locate(ref);
  ASSERT_TRUE(found) << found.error();
  EXPECT_EQ(fs::path(*found), root_ / "media/game.log");
}

// Issue 26: the content hash is XXH3-128 of every byte (vectors from Debian's `xxhsum -H2`).
TEST_F(Media, ContentHashIsXxh3OfEveryByte) {
  const struct {
    std::string bytes, hash;
  } vectors[] = {{"", "99aa06d3014798d86001c324468d497f"},
                 {"abc", "06b05ab6733a618578af5f94892f3950"},
                 {std::string(5000000, '\0'), "214fa6825d280334c3ff1a69423dc19c"}};
  for (const auto& v : vectors) {
    auto h = fileFingerprint(write("v.bin", v.bytes));
    ASSERT_TRUE(h) << h.error();
    EXPECT_EQ(*h, v.hash) << v.bytes.size() << " bytes";
  }
  auto dir = fileFingerprint(root_);
  ASSERT_FALSE(dir);
  EXPECT_NE(dir.error().find("not a regular file"), std::string::npos) << dir.error();
}

// Issue 26: a file of the stored size whose middle differs (outside the first and last MiB the
// old fingerprint read) is not the stored file, at the stored path or in the media folder.
TEST_F(Media, ASameSizeFileWhoseMiddleDiffersIsNotTaken) {
  std::string bytes(3 << 20, 'v');
  const fs::path video = write("old/half1.mp4", bytes);
  const MediaRef ref = refOf(video);
  bytes[bytes.size() / 2] = 'x';
  write("old/half1.mp4", bytes);                          // edited in place
  write("media/a/half1.mp4", bytes);                      // a same-named decoy, listed first
  write("media/b/half1.mp4", std::string(3 << 20, 'v'));  // the real one
  auto media = MediaLocator::open(root_ / "media");
  ASSERT_TRUE(media);
  auto found = media->locate(ref);
  ASSERT_TRUE(found) << found.error();
  EXPECT_EQ(fs::path(*found), root_ / "media/b/half1.mp4");
}

// Rows hashed before issue 26 hold the sampled 16-digit fingerprint; they still resolve.
TEST_F(Media, RowsWithTheOlderSampledFingerprintStillResolve) {
  const fs::path log = write("game/game.log", std::string(3 << 20, 'r'));
  auto sampled = base::sampledFingerprint(log);
  ASSERT_TRUE(sampled) << sampled.error();
  ASSERT_EQ(sampled->size(), 16u);
  const MediaRef ref{log.string(), static_cast<std::int64_t>(fs::file_size(log)), *sampled};
  MediaLocator stored;
  auto found = stored.locate(ref);
  ASSERT_TRUE(found) << found.error();
  EXPECT_EQ(*found, log.string());
}

TEST_F(Media, RowsWithoutSizeResolveByStoredPathOnly) {
  const fs::path log = write("game/game.log", "robot log bytes");
  MediaLocator stored;
  auto found = stored.locate({log.string(), 0, ""});
  ASSERT_TRUE(found) << found.error();
  EXPECT_EQ(*found, log.string());

  write("media/game.log", "robot log bytes");
  auto media = MediaLocator::open(root_ / "media");
  ASSERT_TRUE(media);
  auto miss = media->locate({(root_ / "gone/game.log").string(), 0, ""});
  ASSERT_FALSE(miss);
  EXPECT_NE(miss.error().find("size unknown"), std::string::npos) << miss.error();
  EXPECT_NE(miss.error().find("before schema v7"), std::string::npos) << miss.error();
  EXPECT_EQ(media->hashedFiles(), 0);
}

TEST_F(Media, SizeWithoutHashNeedsTheSameName) {
  write("media/a/half1.mp4", std::string(100, 'v'));
  write("media/b/other.mp4", std::string(200, 'v'));
  auto media = MediaLocator::open(root_ / "media");
  ASSERT_TRUE(media);
  auto found = media->locate({(root_ / "gone/half1.mp4").string(), 100, ""});
  ASSERT_TRUE(found) << found.error();
  EXPECT_EQ(fs::path(*found), root_ / "media/a/half1.mp4");
  auto miss = media->locate({(root_ / "gone/half2.mp4").string(), 200, ""});
  ASSERT_FALSE(miss);
  EXPECT_NE(miss.error().find("another name"), std::string::npos) << miss.error();
}

TEST_F(Media, SymlinkedFoldersAreFollowedAndLoopsEnd) {
  const fs::path log = write("old/game.log", "robot log bytes");
  const MediaRef ref = refOf(log);
  fs::remove(log);
  write("store/game/game.log", "robot log bytes");
  fs::create_directories(root_ / "media");
  fs::create_directory_symlink(root_ / "store", root_ / "media/linked");
  fs::create_directory_symlink(root_ / "media", root_ / "store/loop");
  auto media = MediaLocator::open(root_ / "media");
  ASSERT_TRUE(media);
  auto found = media->locate(ref);
  ASSERT_TRUE(found) << found.error();
  EXPECT_EQ(fs::path(*found).filename(), "game.log");
}

TEST_F(Media, MediaFolderMustBeAFolder) {
  auto missing = MediaLocator::open(root_ / "nothing");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error(), "--media " + (root_ / "nothing").string() + ": no such folder");
  const fs::path file = write("file.txt", "x");
  auto notFolder = MediaLocator::open(file);
  ASSERT_FALSE(notFolder);
  EXPECT_EQ(notFolder.error(), "--media " + file.string() + ": not a folder");
}

}  // namespace
}  // namespace kicklab::pipeline
