// The scene's level of detail through VTK's own camera: above the budget every n-th point until
// the hierarchy arrives, then the points the view needs; a drawn point is always the real point
// (what picking returns), and zoomed in on 1 m every point of it is drawn.

#include <gtest/gtest.h>
#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkCamera.h>
#include <vtkMapper.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <memory>
#include <vector>

#include "core/index/PointHierarchy.h"
#include "tests/support/SyntheticClouds.h"
#include "ui/render/OffscreenRender.h"

namespace lidarscope::ui {
namespace {

/// The drawn points' polydata (the scene's first actor).
vtkPolyData* drawnPoints(CloudScene& scene) {
  vtkActorCollection* actors = scene.renderer()->GetActors();
  actors->InitTraversal();
  return vtkPolyData::SafeDownCast(actors->GetNextActor()->GetMapper()->GetInput());
}

/// Every drawn vertex is at its cloud point's position; returns the drawn cloud indices.
std::vector<std::size_t> checkDrawnAreRealPoints(CloudScene& scene, const core::PointCloud& cloud) {
  vtkPolyData* polyData = drawnPoints(scene);
  std::vector<std::size_t> indices;
  const vtkIdType drawn = polyData->GetNumberOfVerts();
  EXPECT_EQ(static_cast<std::size_t>(drawn), scene.drawnPointCount());
  for (vtkIdType d = 0; d < drawn; ++d) {
    const std::size_t p = scene.cloudIndex(static_cast<std::size_t>(d));
    double position[3];
    polyData->GetPoint(d, position);
    EXPECT_EQ(static_cast<float>(position[0]), cloud.x()[p]);
    EXPECT_EQ(static_cast<float>(position[2]), cloud.z()[p]);
    indices.push_back(p);
  }
  std::sort(indices.begin(), indices.end());
  return indices;
}

TEST(LevelOfDetail, EveryNthUntilTheHierarchyThenByViewWithinTheBudget) {
  const core::PointCloud cloud = test::flatGround(600000, 120.0, 80.0, 0.05, 5);
  CloudScene scene;
  scene.setPointBudget(100000);
  scene.setCloud(cloud);
  EXPECT_EQ(scene.detailMode(), DetailMode::EveryNth);
  EXPECT_EQ(scene.drawnPointCount(), 100000U);
  EXPECT_EQ(scene.cloudIndex(7), 42U);
  EXPECT_FALSE(scene.updateDetail(640, 400)) << "no hierarchy yet: nothing to select";

  scene.setHierarchy(std::make_shared<const core::PointHierarchy>(cloud));
  scene.setCamera(CameraPreset::Top);
  renderOffscreen(scene, 640, 400);
  EXPECT_EQ(scene.detailMode(), DetailMode::Hierarchy);
  EXPECT_LE(scene.drawnPointCount(), 100000U);
  EXPECT_GE(scene.drawnPointCount(), 90000U);
  EXPECT_FALSE(scene.detailComplete());
  const std::vector<std::size_t> drawn = checkDrawnAreRealPoints(scene, cloud);
  EXPECT_EQ(std::adjacent_find(drawn.begin(), drawn.end()), drawn.end()) << "a point drawn twice";
  EXPECT_FALSE(scene.updateDetail(640, 400)) << "the camera has not moved";

  // Playback: only the points that have arrived.
  scene.setVisiblePoints(1000);
  EXPECT_TRUE(scene.updateDetail(640, 400));
  for (const std::size_t p : checkDrawnAreRealPoints(scene, cloud)) {
    ASSERT_LT(p, 1000U);
  }
  // A budget above the cloud draws every point again.
  scene.setVisiblePoints(cloud.size());
  scene.setPointBudget(0);
  EXPECT_TRUE(scene.updateDetail(640, 400));
  EXPECT_EQ(scene.detailMode(), DetailMode::All);
  EXPECT_EQ(scene.drawnPointCount(), cloud.size());
}

TEST(LevelOfDetail, ZoomedOnOneMetreEveryPointOfItIsDrawn) {
  // 3M points at 300 per m2, a budget of 200,000: the overview shows one point in fifteen.
  const core::PointCloud cloud = test::flatGround(3000000, 100.0, 100.0, 0.02, 9);
  CloudScene scene;
  scene.setPointBudget(200000);
  scene.setCloud(cloud);
  scene.setHierarchy(std::make_shared<const core::PointHierarchy>(cloud));
  scene.setCamera(CameraPreset::Iso);
  renderOffscreen(scene, 800, 500);
  ASSERT_EQ(scene.detailMode(), DetailMode::Hierarchy);
  const float cx = 12.3F;
  const float cy = 31.4F;
  std::vector<std::size_t> inside;
  for (std::size_t p = 0; p < cloud.size(); ++p) {
    if (std::abs(cloud.x()[p] - cx) <= 0.5F && std::abs(cloud.y()[p] - cy) <= 0.5F) {
      inside.push_back(p);
    }
  }
  ASSERT_GT(inside.size(), 200U);
  const auto missing = [&]() {
    const std::vector<std::size_t> drawn = checkDrawnAreRealPoints(scene, cloud);
    std::size_t count = 0;
    for (const std::size_t p : inside) {
      count += std::binary_search(drawn.begin(), drawn.end(), p) ? 0U : 1U;
    }
    return count;
  };
  EXPECT_GT(missing(), inside.size() / 2) << "the overview thins the region";

  vtkCamera* camera = scene.renderer()->GetActiveCamera();
  camera->SetFocalPoint(cx, cy, 0.0);
  camera->SetPosition(cx - 1.0, cy - 1.0, 1.2);
  camera->SetViewUp(0.0, 0.0, 1.0);
  scene.renderer()->ResetCameraClippingRange();
  renderOffscreen(scene, 800, 500);
  EXPECT_LE(scene.drawnPointCount(), 200000U);
  EXPECT_EQ(missing(), 0U) << "zoomed in, every point of the 1 m region is drawn";
}

TEST(LevelOfDetail, AMaskHidesPointsInEveryMode) {
  const core::PointCloud cloud = test::flatGround(300000, 60.0, 40.0, 0.05, 6);
  // Hide the points of the western half.
  auto visible = std::make_shared<std::vector<std::uint8_t>>(cloud.size());
  std::size_t shown = 0;
  for (std::size_t p = 0; p < cloud.size(); ++p) {
    (*visible)[p] = cloud.x()[p] > 30.0F ? 1 : 0;
    shown += (*visible)[p];
  }
  const auto onlyVisible = [&](CloudScene& scene, const char* what) {
    const std::vector<std::size_t> drawn = checkDrawnAreRealPoints(scene, cloud);
    EXPECT_FALSE(drawn.empty()) << what;
    std::size_t hidden = 0;
    for (const std::size_t p : drawn) {
      hidden += (*visible)[p] == 0 ? 1U : 0U;
    }
    EXPECT_EQ(hidden, 0U) << what << ": hidden points drawn";
    return drawn.size();
  };
  CloudScene all;  // within the budget: every visible point
  all.setCloud(cloud);
  all.setPointMask(visible);
  EXPECT_EQ(onlyVisible(all, "all"), shown);
  all.setPointMask(nullptr);
  EXPECT_EQ(all.drawnPointCount(), cloud.size()) << "no mask: every point again";

  CloudScene thinned;  // every n-th, then by view
  thinned.setPointBudget(50000);
  thinned.setCloud(cloud);
  thinned.setPointMask(visible);
  EXPECT_NEAR(static_cast<double>(onlyVisible(thinned, "every n-th")), 25000.0, 1000.0);
  thinned.setHierarchy(std::make_shared<const core::PointHierarchy>(cloud));
  thinned.setCamera(CameraPreset::Top);
  renderOffscreen(thinned, 640, 400);
  ASSERT_EQ(thinned.detailMode(), DetailMode::Hierarchy);
  onlyVisible(thinned, "by view");
  // Playback with a mask: the arrived points the mask shows.
  thinned.setVisiblePoints(10000);
  thinned.updateDetail(640, 400);
  for (const std::size_t p : checkDrawnAreRealPoints(thinned, cloud)) {
    ASSERT_LT(p, 10000U);
    ASSERT_EQ((*visible)[p], 1);
  }
}

}  // namespace
}  // namespace lidarscope::ui
