// A folder of frames in the window: Page Down / Page Up open the next and previous file seen from
// the same camera, and Play frames classifies each frame of the folder in turn (a synthetic
// sequence, and the KITTI sweeps of ../shared/data when present).

#include <gtest/gtest.h>
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <QAction>
#include <QFileInfo>
#include <QPushButton>
#include <cstdio>
#include <filesystem>
#include <string>

#include "core/io/CloudIo.h"
#include "tests/support/SyntheticClouds.h"
#include "tests/support/TestData.h"
#include "tests/ui/WindowTestSupport.h"
#include "ui/CloudView.h"
#include "ui/FramePlayback.h"
#include "ui/FramesPanel.h"
#include "ui/MainWindow.h"

namespace lidarscope::ui {
namespace {

using windowtest::waitIdle;
using windowtest::waitUntil;

/// `count` frames of ground with a pole moving along x, frame_000.ply ... (and a file of another
/// kind, which is no frame).
std::vector<std::string> writeSequence(const std::string& dir, int count) {
  std::vector<std::string> paths;
  for (int f = 0; f < count; ++f) {
    core::PointCloud frame = test::flatGround(6000 + 500 * static_cast<std::size_t>(f), 8, 8, 0.01,
                                              600 + static_cast<std::uint32_t>(f));
    const core::PointCloud pole = test::noisySegment(800, 3.0, 0.01, 700);
    for (std::size_t i = 0; i < pole.size(); ++i) {  // upright, at x = f
      frame.x().push_back(static_cast<float>(f) + pole.y()[i]);
      frame.y().push_back(4.0F + pole.z()[i]);
      frame.z().push_back(pole.x()[i] + 1.5F);
    }
    char name[32];
    std::snprintf(name, sizeof name, "/frame_%03d.ply", f);
    paths.push_back(dir + name);
    core::io::writeCloud(paths.back(), frame);
  }
  core::io::writeCloud(dir + "/other.xyz", test::flatGround(100, 1, 1, 0.01, 1));
  return paths;
}

QAction* actionNamed(MainWindow& window, const char* name) {
  return window.findChild<QAction*>(QString::fromUtf8(name));
}

TEST(Frames, PageDownOpensTheNextFileSeenFromTheSameCamera) {
  const std::vector<std::string> frames = writeSequence(test::makeTempDir(), 3);
  EXPECT_EQ(framesBeside(frames[1]).paths, frames) << "the .ply files in name order, no .xyz";
  EXPECT_EQ(framesBeside(frames[1]).current, 1U);
  MainWindow window;
  window.show();
  ASSERT_TRUE(window.openFile(QString::fromStdString(frames[0])) && waitIdle(window));
  vtkCamera* camera = window.view().scene().renderer()->GetActiveCamera();
  camera->Azimuth(40.0);  // the user turned the view
  double before[3];
  camera->GetPosition(before);
  QAction* next = actionNamed(window, "nextFile");
  QAction* previous = actionNamed(window, "previousFile");
  ASSERT_NE(next, nullptr);
  ASSERT_NE(previous, nullptr);
  EXPECT_EQ(next->shortcut(), QKeySequence(Qt::Key_PageDown));
  next->trigger();
  ASSERT_TRUE(waitIdle(window));
  EXPECT_EQ(window.loaded()->path, frames[1]);
  double after[3];
  camera->GetPosition(after);
  EXPECT_EQ(std::vector<double>(before, before + 3), std::vector<double>(after, after + 3))
      << "the next frame is seen from where the last one was";
  next->trigger();
  ASSERT_TRUE(waitIdle(window));
  next->trigger();  // past the last: stays, says so
  ASSERT_TRUE(waitIdle(window));
  EXPECT_EQ(window.loaded()->path, frames[2]);
  EXPECT_TRUE(window.statusText().contains("last file")) << window.statusText().toStdString();
  previous->trigger();
  ASSERT_TRUE(waitIdle(window));
  EXPECT_EQ(window.loaded()->path, frames[1]);
  EXPECT_TRUE(window.framesPanel().playButton()->isEnabled());
}

TEST(Frames, PlayFramesClassifiesEveryFrameOfTheFolderInTurn) {
  const std::vector<std::string> frames = writeSequence(test::makeTempDir(), 4);
  MainWindow window;
  window.show();
  ASSERT_TRUE(window.openFile(QString::fromStdString(frames[1])) && waitIdle(window));
  ASSERT_TRUE(window.startFramePlayback(50.0));
  FramePlayback* playback = window.framePlayback();
  ASSERT_NE(playback, nullptr);
  // From the loaded frame to the last, each shown as the loaded cloud in its classes.
  std::vector<std::string> shown;
  QObject::connect(playback, &FramePlayback::frameReady,
                   [&]() { shown.push_back(window.loaded()->path); });
  ASSERT_TRUE(waitUntil([&]() { return !playback->playing(); }, 60000));
  EXPECT_EQ(shown, std::vector<std::string>(frames.begin() + 1, frames.end()));
  const core::PointCloud& last = *window.loaded()->cloud;
  EXPECT_EQ(last.size(), core::io::readCloud(frames[3]).cloud.size());
  EXPECT_NE(last.findField("class"), nullptr);
  EXPECT_EQ(window.colorBy(), "class");
  EXPECT_TRUE(window.framesPanel().statusText().startsWith("Frame 4 of 4"))
      << window.framesPanel().statusText().toStdString();
  // Stepped by hand: Page Up is the frame before.
  actionNamed(window, "previousFile")->trigger();
  ASSERT_TRUE(waitUntil([&]() { return !playback->busy() && playback->frame()->index == 2; }));
  EXPECT_EQ(window.loaded()->path, frames[2]);
  // Opening another cloud ends the sequence.
  ASSERT_TRUE(window.openFile(QString::fromStdString(frames[0])) && waitIdle(window));
  EXPECT_EQ(window.framePlayback(), nullptr);
}

TEST(Frames, KittiSweepsPlayAsASequence) {
  const std::string first = test::sharedFile("kitti_seq/0000000019.pcd");
  if (first.empty()) {
    GTEST_SKIP() << "no KITTI sweeps in ../shared/data/kitti_seq (see its README)";
  }
  const std::string dir = std::filesystem::path(first).parent_path().string();
  MainWindow window;
  window.show();
  ASSERT_TRUE(window.openFile(QString::fromStdString(dir + "/0000000019.pcd")) && waitIdle(window));
  ASSERT_TRUE(window.startFramePlayback(10.0));
  FramePlayback* playback = window.framePlayback();
  ASSERT_TRUE(waitUntil([&]() { return !playback->playing(); }, 120000));
  EXPECT_EQ(playback->playedFrames(), framesBeside(dir + "/0000000019.pcd").paths.size() - 19);
  const core::PointCloud& cloud = *window.loaded()->cloud;
  EXPECT_GT(cloud.size(), 50000U);
  EXPECT_NE(cloud.findField("class"), nullptr);
  EXPECT_GT(playback->frame()->timing.classifiedVoxels, 1000U);
}

}  // namespace
}  // namespace lidarscope::ui
