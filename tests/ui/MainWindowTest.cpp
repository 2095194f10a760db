// The window as a user drives it: open, compute, tune a threshold, inspect, cancel, export,
// screenshot, bad input; and the event loop stays responsive while a 1M-point job runs.

#include <gtest/gtest.h>
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <QAction>
#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFileInfo>
#include <QFileSystemModel>
#include <QMenu>
#include <QRadioButton>
#include <QRegularExpression>
#include <QSettings>
#include <QSlider>
#include <QSpinBox>
#include <QTableWidget>
#include <QTimer>
#include <QToolButton>
#include <QTreeView>
#include <QUndoStack>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>

#include "core/classify/Evaluation.h"
#include "core/classify/ForestTraining.h"
#include "core/classify/MixtureClassifier.h"
#include "core/common/Error.h"
#include "core/common/Resources.h"
#include "core/io/CloudIo.h"
#include "core/io/LasClasses.h"
#include "core/ndt/NdtOctree.h"
#include "core/scale/ScaleSelection.h"
#include "tests/support/SyntheticClouds.h"
#include "tests/support/TestData.h"
#include "tests/ui/WindowTestSupport.h"
#include "ui/CloudView.h"
#include "ui/ConfusionView.h"
#include "ui/MainWindow.h"
#include "ui/ParametersPanel.h"
#include "ui/ScreenshotDialog.h"
#include "ui/TaskRunner.h"
#include "ui/render/OffscreenRender.h"

namespace lidarscope::ui {
namespace {

using windowtest::computeWithThresholds;
using windowtest::countClass;
using windowtest::openScene;
using windowtest::waitIdle;
using windowtest::waitUntil;
using windowtest::writeScene;

TEST(MainWindow, OpensAFileAndSummarisesIt) {
  MainWindow window;
  window.show();
  const std::string path = writeScene(test::makeTempDir());
  ASSERT_TRUE(window.openFile(QString::fromStdString(path)));
  ASSERT_TRUE(waitIdle(window));
  ASSERT_NE(window.loaded(), nullptr) << window.statusText().toStdString();
  EXPECT_EQ(window.loaded()->cloud->size(), 30000U);
  EXPECT_TRUE(window.infoText().contains("30000 points")) << window.infoText().toStdString();
  EXPECT_TRUE(window.infoText().contains("density")) << window.infoText().toStdString();
  EXPECT_EQ(window.colorBy(), "elevation");
  // The file tree shows the cloud's folder, with the cloud selected.
  auto* tree = window.findChild<QTreeView*>();
  ASSERT_NE(tree, nullptr);
  auto* files = qobject_cast<QFileSystemModel*>(tree->model());
  ASSERT_NE(files, nullptr);
  const QFileInfo opened(QString::fromStdString(path));
  EXPECT_EQ(files->filePath(tree->currentIndex()), opened.absoluteFilePath());
  EXPECT_EQ(files->filePath(tree->rootIndex()), opened.absolutePath());
}

TEST(MainWindow, TheLastSessionsCloudAndColouringComeBack) {
  core::PointCloud ground = test::flatGround(5000, 4, 4, 0.01, 104);
  float* intensity = ground.addField("intensity", core::ScalarType::Float32).data<float>();
  for (std::size_t i = 0; i < ground.size(); ++i) {
    intensity[i] = static_cast<float>(i % 100);
  }
  const std::string path = test::makeTempDir() + "/ground.ply";
  core::io::writeCloud(path, ground);
  {
    MainWindow first;
    first.show();
    ASSERT_TRUE(first.openFile(QString::fromStdString(path)));
    ASSERT_TRUE(waitIdle(first));
    first.setColorBy("intensity");
    first.close();  // saves the settings
  }
  MainWindow second;
  second.show();
  ASSERT_TRUE(second.restoreLastSession());
  ASSERT_TRUE(waitIdle(second));
  ASSERT_NE(second.loaded(), nullptr);
  EXPECT_EQ(second.loaded()->path, path);
  EXPECT_EQ(second.colorBy(), "intensity");
  QSettings().setValue("recentFiles", QStringList{QStringLiteral("/nonexistent/cloud.pcd")});
  MainWindow third;
  EXPECT_FALSE(third.restoreLastSession()) << "a vanished file is not reopened";
}

TEST(MainWindow, AModelFileReplacesTheBundledOneAndBadFilesAreRefused) {
  MainWindow window;
  window.show();
  const std::string dir = test::makeTempDir();
  std::ofstream(dir + "/bad.json") << "{ not json";
  EXPECT_FALSE(window.loadModelFile(QString::fromStdString(dir + "/bad.json")));
  EXPECT_TRUE(window.statusText().contains("bad.json")) << window.statusText().toStdString();
  // A copy of the bundled model with other training settings: it is the one Compute checks (and
  // finds unfit for the panel's 0.4 m, so the thresholds classify).
  core::MixtureModel model = core::MixtureModel::load(core::mixturesModelPath());
  model.supportRadius = 0.6;
  model.save(dir + "/r06.json");
  ASSERT_TRUE(window.loadModelFile(QString::fromStdString(dir + "/r06.json")));
  ASSERT_TRUE(openScene(window));
  ASSERT_TRUE(window.compute());
  EXPECT_TRUE(window.statusText().contains("model trained at 0.6 m"))
      << window.statusText().toStdString();
  ASSERT_TRUE(waitIdle(window));
  EXPECT_TRUE(window.parameters().thresholdsChoice()->isChecked());
  model.scaleSelection = "mitra";
  model.save(dir + "/mitra.json");
  EXPECT_FALSE(window.loadModelFile(QString::fromStdString(dir + "/mitra.json")));
}

TEST(MainWindow, TheBundledForestIsTheDefaultAndTheMenuSwitchesToTheMixtures) {
  const std::string sample =
      std::string(LIDARSCOPE_SOURCE_DIR) + "/samples/oakland_part3_am_excerpt.xyz_label_conf";
  const core::PointCloud cloud = core::io::readCloud(sample).cloud;
  // What the core gives with each bundled model at its own settings (the panel's defaults).
  const core::ClassifierModel forest = core::ClassifierModel::load(core::defaultModelPath());
  const core::MixtureModel mixtures = core::MixtureModel::load(core::mixturesModelPath());
  core::FeatureRun run;
  run.run(cloud, forest.trainedSettings());
  const core::ModelInputs inputs = core::prepareModelInputs(run, forest.forest());
  core::VoxelClasses byForest;
  core::VoxelClassifier classifier;
  classifier.forest = forest.forest();
  classifier.inputs = &inputs;
  core::classifyVoxels(run, classifier, 1, byForest);
  core::VoxelClasses byMixtures;
  core::VoxelClassifier mixtureClassifier;
  mixtureClassifier.mixtures = &mixtures;
  mixtureClassifier.usePriors = mixtures.usePriors;
  core::classifyVoxels(run, mixtureClassifier, 1, byMixtures);
  ASSERT_NE(byForest.label, byMixtures.label) << "the two models must be told apart";

  MainWindow window;
  window.show();
  EXPECT_TRUE(window.parameters().modelChoice()->text().startsWith("Random forest"))
      << window.parameters().modelChoice()->text().toStdString();
  ASSERT_TRUE(window.openFile(QString::fromStdString(sample)));
  ASSERT_TRUE(waitIdle(window));
  ASSERT_TRUE(window.compute());
  ASSERT_TRUE(waitIdle(window));
  ASSERT_NE(window.analysis(), nullptr) << window.statusText().toStdString();
  EXPECT_EQ(window.analysis()->classes().label, byForest.label);
  EXPECT_EQ(window.analysis()->classes().confidence, byForest.confidence);
  auto* toMixtures = window.findChild<QAction*>(QStringLiteral("bundledMixtures"));
  ASSERT_NE(toMixtures, nullptr);
  toMixtures->trigger();  // computes again: the shown classes are the mixtures'
  EXPECT_EQ(window.parameters().modelChoice()->text(), "Gaussian mixtures (bundled)");
  ASSERT_TRUE(waitIdle(window));
  EXPECT_EQ(window.analysis()->classes().label, byMixtures.label);
  window.findChild<QAction*>(QStringLiteral("bundledForest"))->trigger();
  EXPECT_EQ(window.parameters().modelChoice()->text(), "Random forest (bundled)");
  ASSERT_TRUE(waitIdle(window));
  EXPECT_EQ(window.analysis()->classes().label, byForest.label);
}

TEST(MainWindow, AForestModelClassifiesAsTheCoreDoesAndPlaysWithTheBundledMixtures) {
  // A small forest grown on the bundled Oakland excerpt, at two radii with the column context.
  const std::string sample =
      std::string(LIDARSCOPE_SOURCE_DIR) + "/samples/oakland_part3_am_excerpt.xyz_label_conf";
  const core::PointCloud cloud = core::io::readCloud(sample).cloud;
  const core::LabelMap map = core::LabelMap::read(
      std::string(LIDARSCOPE_SOURCE_DIR) + "/samples/oakland_classes.csv", "geometric");
  core::AnalysisSettings settings;
  settings.supportRadius = 0.4;
  core::FeatureRun run;
  run.run(cloud, settings);
  core::ForestModel probe;
  probe.radii = {0.4, 0.8};
  probe.contextFeatures = {"height_above_ground"};
  const core::ModelInputs inputs = core::prepareModelInputs(run, &probe);
  core::ForestTrainingSet training(
      map, {"linearity", "planarity", "scattering", "verticality", "height_above_ground"});
  training.add(cloud, inputs.forestInputs(run), run.grid().pointVoxel());
  core::ForestOptions options;
  options.trees = 8;
  const core::ForestModel forest = training.fit(settings, probe.radii, options);
  const std::string dir = test::makeTempDir();
  forest.save(dir + "/forest.json");
  // The same forest classifies the same voxels in the core.
  core::VoxelClasses expected;
  core::VoxelClassifier classifier;
  classifier.forest = &forest;
  classifier.inputs = &inputs;
  core::classifyVoxels(run, classifier, 1, expected);

  MainWindow window;
  window.show();
  ASSERT_TRUE(window.loadModelFile(QString::fromStdString(dir + "/forest.json")));
  EXPECT_TRUE(window.statusText().contains("random forest, 8 trees at 0.4/0.8 m"))
      << window.statusText().toStdString();
  ASSERT_TRUE(window.openFile(QString::fromStdString(sample)));
  ASSERT_TRUE(waitIdle(window));
  ASSERT_TRUE(window.compute());
  ASSERT_TRUE(waitIdle(window));
  ASSERT_NE(window.analysis(), nullptr) << window.statusText().toStdString();
  EXPECT_EQ(window.analysis()->classes().label, expected.label);
  EXPECT_EQ(window.analysis()->classes().confidence, expected.confidence);
  // Playing follows arriving points with mixtures: the bundled ones, and the window says so.
  ASSERT_TRUE(window.startPlayback(100000.0, core::SupportMethod::Fast, false))
      << window.statusText().toStdString();
  EXPECT_TRUE(window.statusText().contains("bundled mixtures"))
      << window.statusText().toStdString();
  window.stopPlayback();
  ASSERT_TRUE(waitIdle(window));
}

TEST(MainWindow, ScoresAgainstLabelsAreEvalsConfusionMatrix) {
  MainWindow window;
  window.show();
  EXPECT_FALSE(window.scoreAgainstLabels()) << "nothing computed";
  const std::string sample =
      std::string(LIDARSCOPE_SOURCE_DIR) + "/samples/oakland_part3_am_excerpt.xyz_label_conf";
  ASSERT_TRUE(window.openFile(QString::fromStdString(sample)));
  ASSERT_TRUE(waitIdle(window));
  ASSERT_TRUE(window.compute());
  ASSERT_TRUE(waitIdle(window));
  ASSERT_TRUE(window.scoreAgainstLabels()) << window.statusText().toStdString();
  // What eval counts for the same classes and the table's geometric column.
  const core::LabelMap map = core::LabelMap::read(
      std::string(LIDARSCOPE_SOURCE_DIR) + "/samples/oakland_classes.csv", "geometric");
  core::Evaluation expected(map.classes());
  expected.add(*window.loaded()->cloud, window.analysis()->run->grid(),
               window.analysis()->classes(), map);
  const ConfusionView* view = window.scoresView();
  ASSERT_NE(view, nullptr);
  const QTableWidget* matrix = view->matrix();
  ASSERT_EQ(matrix->rowCount(), static_cast<int>(map.classes().size()));
  ASSERT_EQ(matrix->columnCount(), static_cast<int>(map.classes().size()) + 1);
  for (int r = 0; r < matrix->rowCount(); ++r) {
    EXPECT_EQ(matrix->verticalHeaderItem(r)->text().toStdString(),
              map.classes()[static_cast<std::size_t>(r)]);
    for (int c = 0; c < matrix->columnCount(); ++c) {
      EXPECT_EQ(matrix->item(r, c)->text().section(' ', 0, 0).toULongLong(),
                expected.confusion()[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)]);
    }
  }
  EXPECT_TRUE(view->summary().contains(QString::number(expected.macroF1(), 'f', 3)))
      << view->summary().toStdString();
  EXPECT_TRUE(view->csv().startsWith("labelled/predicted,scatter,linear,surface,unknown"))
      << view->csv().toStdString();
}

TEST(MainWindow, TrainsOnTheLabelsShowsCrossValidatedScoresAndUsesOrSavesTheModel) {
  // A whole Oakland block: the bundled excerpt's classes lie in one corner each, so some strip of
  // it always lacks a class (the window says so, as the training below would).
  const std::string block = test::sharedFile("oakland/oakland_part3_ap.xyz_label_conf");
  const std::string table = test::sharedFile("oakland/classes.csv");
  if (block.empty() || table.empty()) {
    GTEST_SKIP() << "the Oakland blocks are not in ../shared/data/oakland";
  }
  const std::string folder = test::makeTempDir();
  std::filesystem::copy_file(block, folder + "/oakland_part3_ap.xyz_label_conf");
  std::filesystem::copy_file(table, folder + "/oakland_classes.csv");
  const std::string sample = folder + "/oakland_part3_ap.xyz_label_conf";
  MainWindow window;
  window.show();
  ASSERT_TRUE(window.openFile(QString::fromStdString(sample)));
  ASSERT_TRUE(waitIdle(window));
  EXPECT_FALSE(window.trainFromLabels({"no_such_column", core::ModelKind::Mixtures, 3}));
  ASSERT_TRUE(window.trainFromLabels({"geometric", core::ModelKind::Mixtures, 2}));
  ASSERT_TRUE(waitIdle(window));
  ASSERT_NE(window.trainedModel(), nullptr) << window.statusText().toStdString();
  EXPECT_EQ(window.trainedModel()->kind(), core::ModelKind::Mixtures);
  // Every labelled point is scored once, in the strip it was held out with.
  const core::LabelMap map = core::LabelMap::read(table, "geometric");
  const core::PointField& labels = window.loaded()->cloud->field("label");
  std::size_t labelled = 0;
  for (std::size_t p = 0; p < labels.size(); ++p) {
    labelled += map.classOf(std::llround(labels.valueAsDouble(p))) ? 1 : 0;
  }
  const ConfusionView* view = window.scoresView();
  ASSERT_NE(view, nullptr);
  EXPECT_TRUE(view->summary().contains(QString("%1 labelled points").arg(labelled)))
      << view->summary().toStdString();
  EXPECT_TRUE(view->summary().contains("cross-validated over 2 strips"))
      << view->summary().toStdString();
  const std::string dir = test::makeTempDir();
  ASSERT_TRUE(window.saveTrainedModel(QString::fromStdString(dir + "/trained.json")));
  const core::ClassifierModel saved = core::ClassifierModel::load(dir + "/trained.json");
  EXPECT_EQ(saved.classNames(), window.trainedModel()->classNames());
  ASSERT_TRUE(window.useTrainedModel());
  ASSERT_TRUE(waitIdle(window));
  EXPECT_TRUE(window.statusText().contains("trained on this cloud") ||
              window.logText().contains("trained on this cloud"))
      << window.statusText().toStdString();
  ASSERT_NE(window.analysis(), nullptr);
  EXPECT_EQ(window.analysis()->classes().names, saved.classNames());
}

TEST(MainWindow, OaklandLabelsShowTheirClassNames) {
  MainWindow window;
  window.show();
  const std::string sample =
      std::string(LIDARSCOPE_SOURCE_DIR) + "/samples/oakland_part3_am_excerpt.xyz_label_conf";
  ASSERT_TRUE(window.openFile(QString::fromStdString(sample)));
  ASSERT_TRUE(waitIdle(window));
  window.setColorBy("label");
  const std::vector<std::string> entries = window.legendEntries();
  ASSERT_FALSE(entries.empty());
  EXPECT_NE(std::find(entries.begin(), entries.end(), "facade (1400)"), entries.end())
      << "first entry: " << entries.front();
  // The table's class columns colour too: the five classes of the Oakland paper.
  const core::PointCloud& cloud = *window.loaded()->cloud;
  const core::LabelMap oakland5 = core::LabelMap::read(
      std::string(LIDARSCOPE_SOURCE_DIR) + "/samples/oakland_classes.csv", "oakland5");
  const core::PointField& labels = cloud.field("label");
  const core::PointField& five = cloud.field("label_oakland5");
  for (std::size_t p = 0; p < cloud.size(); p += 101) {
    const auto index = oakland5.classOf(std::llround(labels.valueAsDouble(p)));
    ASSERT_EQ(five.valueAsDouble(p), index ? *index : 255) << p;
  }
  window.setColorBy("label_oakland5");
  std::vector<std::string> named;  // the legend's names, without their values
  for (const std::string& entry : window.legendEntries()) {
    named.push_back(entry.substr(0, entry.find(" (")));
  }
  for (const char* name : {"facade", "ground", "vegetation", "pole"}) {
    EXPECT_NE(std::find(named.begin(), named.end(), name), named.end()) << name;
  }
  for (const std::string& name : named) {
    const auto& known = oakland5.classes();
    EXPECT_TRUE(name == "ignore" || std::find(known.begin(), known.end(), name) != known.end())
        << name;
  }
  EXPECT_NE(cloud.findField("label_geometric"), nullptr);
}

TEST(MainWindow, TheFilesOwnConfidenceStaysBesideTheClassifiers) {
  MainWindow window;
  window.show();
  const std::string sample =
      std::string(LIDARSCOPE_SOURCE_DIR) + "/samples/oakland_part3_am_excerpt.xyz_label_conf";
  ASSERT_TRUE(window.openFile(QString::fromStdString(sample)));
  ASSERT_TRUE(waitIdle(window));
  ASSERT_TRUE(computeWithThresholds(window));
  const core::PointCloud& shown = *window.analysis()->cloud;
  EXPECT_EQ(shown.field("confidence"), window.loaded()->cloud->field("confidence"))
      << "the labelling's confidence was replaced";
  ASSERT_NE(shown.findField("lidarscope_confidence"), nullptr);
  QStringList choices;
  for (QComboBox* box : window.findChildren<QComboBox*>()) {
    if (box->findText(QStringLiteral("elevation")) >= 0) {
      for (int i = 0; i < box->count(); ++i) {
        choices << box->itemText(i);
      }
    }
  }
  EXPECT_TRUE(choices.contains(QStringLiteral("confidence"))) << choices.join(' ').toStdString();
  EXPECT_TRUE(choices.contains(QStringLiteral("lidarscope_confidence")));
  EXPECT_EQ(choices.count(QStringLiteral("confidence")), 1);
}

TEST(MainWindow, TheInspectorListsTheFilesFieldsAndMeasuresBetweenPicks) {
  const std::string dir = test::makeTempDir();
  std::ofstream(dir + "/cloud.xyz") << "x y z label intensity\n0 0 0 7 0.25\n3 4 0 9 0.5\n";
  std::ofstream(dir + "/survey_classes.csv") << "code,name\n7,kerb\n9,hedge\n";
  MainWindow window;
  window.show();
  ASSERT_TRUE(window.openFile(QString::fromStdString(dir + "/cloud.xyz")));
  ASSERT_TRUE(waitIdle(window));
  window.inspectPoint(0);
  EXPECT_TRUE(window.inspectorText().contains("label kerb (7)"))
      << window.inspectorText().toStdString();
  EXPECT_TRUE(window.inspectorText().contains("intensity 0.250"));
  EXPECT_FALSE(window.inspectorText().contains(" m from point")) << "nothing picked before";
  window.inspectPoint(1);
  EXPECT_TRUE(window.inspectorText().contains("5.000 m from point 0"))
      << window.inspectorText().toStdString();
  EXPECT_TRUE(window.inspectorText().contains("label hedge (9)"));
}

TEST(MainWindow, LabelNamesComeFromTheTableBesideTheCloud) {
  // Any dataset: its own code table (a *classes.csv beside the cloud) names the legend's labels.
  const std::string dir = test::makeTempDir();
  std::ofstream(dir + "/cloud.xyz") << "x y z label\n0 0 0 7\n1 0 0 7\n0 1 0 9\n";
  std::ofstream(dir + "/survey_classes.csv") << "code,name\n7,kerb\n9,hedge\n";
  MainWindow window;
  window.show();
  ASSERT_TRUE(window.openFile(QString::fromStdString(dir + "/cloud.xyz")));
  ASSERT_TRUE(waitIdle(window));
  window.setColorBy("label");
  std::vector<std::string> entries = window.legendEntries();
  EXPECT_NE(std::find(entries.begin(), entries.end(), "kerb (7)"), entries.end())
      << entries.front();
  EXPECT_NE(std::find(entries.begin(), entries.end(), "hedge (9)"), entries.end());
  // Without a table the codes stand alone.
  const std::string bare = test::makeTempDir();
  std::ofstream(bare + "/cloud.xyz") << "x y z label\n0 0 0 7\n1 0 0 7\n0 1 0 9\n";
  ASSERT_TRUE(window.openFile(QString::fromStdString(bare + "/cloud.xyz")));
  ASSERT_TRUE(waitIdle(window));
  window.setColorBy("label");
  entries = window.legendEntries();
  EXPECT_EQ(std::find(entries.begin(), entries.end(), "kerb (7)"), entries.end());
  EXPECT_FALSE(entries.empty());
}

TEST(MainWindow, ThresholdsRecolourWithoutRecomputingFeatures) {
  MainWindow window;
  window.show();
  ASSERT_TRUE(openScene(window));
  ASSERT_TRUE(computeWithThresholds(window));
  ASSERT_NE(window.analysis(), nullptr) << window.statusText().toStdString();
  EXPECT_EQ(window.featureRuns(), 1);
  EXPECT_EQ(window.colorBy(), "class") << "after Compute the view shows the classes";
  const core::PointCloud& cloud = *window.analysis()->cloud;
  const std::size_t linear = countClass(cloud, 1);
  EXPECT_GT(linear, 2000U) << "the wire";
  EXPECT_GT(countClass(cloud, 2), 15000U) << "the ground";
  // A linearity threshold of 1.0 leaves nothing linear: recoloured at once, same features.
  window.parameters().linearSlider()->setValue(100);
  EXPECT_EQ(countClass(*window.analysis()->cloud, 1), 0U);
  window.parameters().linearSlider()->setValue(60);
  EXPECT_EQ(countClass(*window.analysis()->cloud, 1), linear);
  EXPECT_EQ(window.featureRuns(), 1);
}

TEST(MainWindow, ShowClassesHidesTheUntickedClassesPoints) {
  MainWindow window;
  window.show();
  ASSERT_TRUE(openScene(window));
  ASSERT_TRUE(computeWithThresholds(window));
  const Analysis* analysis = window.analysis();
  ASSERT_NE(analysis, nullptr);
  CloudScene& scene = window.view().scene();
  const std::size_t all = scene.drawnPointCount();
  const std::size_t surface = countClass(*analysis->cloud, 2);
  ASSERT_GT(surface, 1000U);
  window.setClassShown(2, false);  // a user inspecting the wire hides the ground
  EXPECT_EQ(scene.drawnPointCount(), all - surface);
  for (std::size_t d = 0; d < scene.drawnPointCount(); ++d) {
    const std::size_t p = scene.cloudIndex(d);
    ASSERT_NE(analysis->classes().label[analysis->run->grid().pointVoxel()[p]], 2)
        << "a surface point is drawn";
  }
  // Reclassifying keeps the filter; showing the class again draws every point.
  window.parameters().linearSlider()->setValue(70);
  EXPECT_TRUE(scene.hasPointMask());
  window.setClassShown(2, true);
  EXPECT_FALSE(scene.hasPointMask());
  EXPECT_EQ(scene.drawnPointCount(), all);
  // The same filter from the buttons under the Parameters panel, in step with the menu.
  QToolButton* surfaceButton = nullptr;
  for (QToolButton* button : window.findChildren<QToolButton*>()) {
    if (button->defaultAction() != nullptr && button->defaultAction()->text() == "surface") {
      surfaceButton = button;
    }
  }
  ASSERT_NE(surfaceButton, nullptr);
  surfaceButton->click();
  EXPECT_EQ(scene.drawnPointCount(), all - surface);
  for (QAction* action : window.findChildren<QAction*>(QStringLiteral("showClass"))) {
    EXPECT_EQ(action->isChecked(), action->data().toUInt() != 2U) << action->text().toStdString();
  }
  surfaceButton->click();
  EXPECT_EQ(scene.drawnPointCount(), all);
}

TEST(MainWindow, TheViewTimesItsOwnFramesAndACommandLineBudgetIsNotRemembered) {
  MainWindow window;
  window.show();
  QSettings().setValue("view/pointBudget", 1000000);
  window.setPointBudget(10000, false);
  EXPECT_EQ(QSettings().value("view/pointBudget").toULongLong(), 1000000U);
  ASSERT_TRUE(openScene(window));
  ASSERT_TRUE(waitUntil([&]() { return window.viewIndexed(); }));
  CloudScene& scene = window.view().scene();
  const OrbitTiming byView = window.view().measureOrbit(3);
  EXPECT_EQ(scene.detailMode(), DetailMode::Hierarchy);
  EXPECT_LE(scene.drawnPointCount(), 10000U);
  EXPECT_GT(byView.frameSeconds, 0.0);
  EXPECT_GT(byView.refineSeconds, 0.0) << "each step at rest selects for the new view";
  window.setPointBudget(0, false);  // every point: nothing to select
  const OrbitTiming whole = window.view().measureOrbit(2);
  EXPECT_EQ(scene.drawnPointCount(), scene.pointCount());
  EXPECT_GT(whole.frameSeconds, 0.0);
  EXPECT_EQ(whole.refineSeconds, 0.0);
  EXPECT_THROW(window.view().measureOrbit(0), core::ParameterError);
  EXPECT_EQ(QSettings().value("view/pointBudget").toULongLong(), 1000000U);
}

TEST(MainWindow, TheViewsRightClickMenuHidesThePointsClassAndShowsThemAgain) {
  MainWindow window;
  window.show();
  ASSERT_TRUE(openScene(window));
  ASSERT_TRUE(computeWithThresholds(window));
  const Analysis* analysis = window.analysis();
  CloudScene& scene = window.view().scene();
  const std::size_t all = scene.drawnPointCount();
  // A ground point: the flat square is the surface class.
  std::size_t ground = 0;
  const auto& pointVoxel = analysis->run->grid().pointVoxel();
  while (analysis->classes().label[pointVoxel[ground]] != 2) {
    ++ground;
  }
  const auto actionNamed = [](QMenu* menu, const QString& prefix) -> QAction* {
    for (QAction* action : menu->actions()) {
      if (QString(action->text()).remove('&').startsWith(prefix)) {
        return action;
      }
    }
    return nullptr;
  };
  std::unique_ptr<QMenu> menu(window.viewMenuFor(ground));
  QAction* hide = actionNamed(menu.get(), QStringLiteral("Hide class surface"));
  ASSERT_NE(hide, nullptr);
  ASSERT_NE(actionNamed(menu.get(), QStringLiteral("Inspect point")), nullptr);
  EXPECT_EQ(actionNamed(menu.get(), QStringLiteral("Show every class")), nullptr);
  hide->trigger();
  EXPECT_EQ(scene.drawnPointCount(), all - countClass(*analysis->cloud, 2));
  // Over empty space: no point entries, but the way back.
  menu.reset(window.viewMenuFor(std::nullopt));
  EXPECT_EQ(actionNamed(menu.get(), QStringLiteral("Inspect point")), nullptr);
  QAction* showAll = actionNamed(menu.get(), QStringLiteral("Show every class"));
  ASSERT_NE(showAll, nullptr);
  showAll->trigger();
  EXPECT_EQ(scene.drawnPointCount(), all);
  ASSERT_NE(actionNamed(menu.get(), QStringLiteral("Zoom to fit")), nullptr);
}

TEST(MainWindow, EditUndoTakesBackABadParameter) {
  MainWindow window;
  window.show();
  ParametersPanel& panel = window.parameters();
  const core::AnalysisSettings start = panel.analysisSettings();
  QDoubleSpinBox* radius = nullptr;
  for (QDoubleSpinBox* box : panel.findChildren<QDoubleSpinBox*>()) {
    if (box->value() == start.supportRadius && box->suffix() == QStringLiteral(" m")) {
      radius = box;
    }
  }
  ASSERT_NE(radius, nullptr);
  // A user types 2.5 m and leaves the box; then switches to the thresholds.
  radius->setValue(2.5);
  emit radius->editingFinished();
  panel.thresholdsChoice()->click();
  ASSERT_EQ(panel.analysisSettings().supportRadius, 2.5);
  ASSERT_FALSE(panel.classifierSettings().useModel);
  QUndoStack& undo = window.undoStack();
  EXPECT_EQ(undo.count(), 2);
  undo.undo();
  EXPECT_TRUE(panel.classifierSettings().useModel) << "the classifier choice back";
  EXPECT_EQ(panel.analysisSettings().supportRadius, 2.5);
  undo.undo();
  EXPECT_EQ(panel.analysisSettings().supportRadius, start.supportRadius) << "the radius back";
  undo.redo();
  EXPECT_EQ(panel.analysisSettings().supportRadius, 2.5);
  // Leaving a box unchanged is no step.
  emit radius->editingFinished();
  EXPECT_EQ(undo.count(), 2);
}

TEST(MainWindow, ANewRadiusReusesTheVoxelGrid) {
  MainWindow window;
  window.show();
  ASSERT_TRUE(openScene(window));
  ASSERT_TRUE(computeWithThresholds(window));
  const core::VoxelGrid* grid = &window.analysis()->run->grid();
  core::AnalysisSettings settings = window.parameters().analysisSettings();
  settings.supportRadius = 0.6;
  window.parameters().setAnalysisSettings(settings);
  window.compute();
  ASSERT_TRUE(waitIdle(window));
  EXPECT_EQ(&window.analysis()->run->grid(), grid) << "same grid, only support and features rerun";
  EXPECT_EQ(window.analysis()->run->support().stats.k, 13);
  settings.voxelSize = 0.2;
  window.parameters().setAnalysisSettings(settings);
  window.compute();
  ASSERT_TRUE(waitIdle(window));
  EXPECT_EQ(window.analysis()->run->grid().voxelSize(), 0.2)
      << "a new voxel size builds a new grid";
}

TEST(MainWindow, ScaleSelectionAddsTheScaleFieldsAndColoursByRadius) {
  MainWindow window;
  window.show();
  ASSERT_TRUE(openScene(window));
  ASSERT_TRUE(computeWithThresholds(window));
  EXPECT_FALSE(window.selectScales(-0.01)) << "a negative noise is refused";
  ASSERT_TRUE(window.selectScales(0.02));
  EXPECT_DOUBLE_EQ(window.scaleNoise(), 0.02) << "the next dialog offers the noise just used";
  ASSERT_TRUE(waitIdle(window));
  const core::PointCloud* shown = window.analysis()->cloud.get();
  ASSERT_NE(shown->findField("scale_radius"), nullptr) << window.statusText().toStdString();
  EXPECT_NE(shown->findField("class"), nullptr) << "the voxel classes stay";
  EXPECT_EQ(window.colorBy(), "scale_radius");
  // The radii are the core's: the k-th neighbour distance, within the k range.
  const auto& k = shown->field("scale_k");
  for (std::size_t i = 0; i < shown->size(); i += 997) {
    EXPECT_GE(k.valueAsDouble(i), core::ScaleParameters{}.kMin);
    EXPECT_LE(k.valueAsDouble(i), core::ScaleParameters::kMaxCeiling);
  }
}

TEST(MainWindow, NdtCellsAreDrawnAsEllipsoidsAndHidden) {
  MainWindow window;
  window.show();
  ASSERT_TRUE(openScene(window));
  ASSERT_TRUE(window.showNdtCells(0.5, true));
  ASSERT_TRUE(waitIdle(window));
  const core::NdtOctree direct(*window.loaded()->cloud, [] {
    core::NdtOptions o;
    o.cellSize = 0.5;
    return o;
  }());
  EXPECT_EQ(window.view().scene().ellipsoidCount(), direct.cellCount())
      << "the core's cells, one each";
  EXPECT_GT(direct.cellCount(), 10U);
  EXPECT_TRUE(window.statusText().contains("NDT-Octree cells"))
      << window.statusText().toStdString();
  window.showNdtCells(0.0);
  EXPECT_EQ(window.view().scene().ellipsoidCount(), 0U);
}

TEST(MainWindow, InspectorShowsTheSupportOfAPickedPoint) {
  MainWindow window;
  window.show();
  ASSERT_TRUE(openScene(window));
  window.inspectPoint(0);
  EXPECT_TRUE(window.inspectorText().contains("compute features"))
      << window.inspectorText().toStdString();
  window.compute();
  ASSERT_TRUE(waitIdle(window));
  window.inspectPoint(100);  // a ground point
  const std::string text = window.inspectorText().toStdString();
  EXPECT_NE(text.find("support 9\u00b3 voxels"), std::string::npos) << text;
  EXPECT_NE(text.find("class surface"), std::string::npos) << text;
}

TEST(MainWindow, CancelledComputeKeepsThePreviousResult) {
  MainWindow window;
  window.show();
  window.openFile(QString::fromStdString(writeScene(test::makeTempDir(), 30)));  // 900k points
  ASSERT_TRUE(waitIdle(window));
  window.parameters().thresholdsChoice()->setChecked(true);
  window.compute();
  ASSERT_TRUE(waitIdle(window));
  ASSERT_NE(window.analysis(), nullptr);
  const core::FeatureRun* before = window.analysis()->run.get();
  window.compute();
  window.tasks().cancel();
  ASSERT_TRUE(waitIdle(window));
  EXPECT_TRUE(window.statusText().contains("cancelled")) << window.statusText().toStdString();
  ASSERT_NE(window.analysis(), nullptr);
  EXPECT_EQ(window.analysis()->run.get(), before);
  EXPECT_EQ(window.featureRuns(), 1);
}

TEST(MainWindow, EventLoopStaysResponsiveDuringAComputeJob) {
  MainWindow window;
  window.show();
  // 9M points: Compute runs about a second, in tiles.
  window.openFile(QString::fromStdString(writeScene(test::makeTempDir(), 300)));
  ASSERT_TRUE(waitIdle(window));
  // Let the view draw the loaded cloud first (its paint is deferred to the event loop), as it has
  // by the time a user clicks Compute.
  QElapsedTimer settle;
  settle.start();
  waitUntil([&settle]() { return settle.elapsed() > 2000; });
  window.parameters().thresholdsChoice()->setChecked(true);
  windowtest::EventLoopGapMeter meter;
  ASSERT_TRUE(window.compute());
  meter.start();
  // The job's time on the worker; applying its result (colours, a redraw) is measured apart.
  qint64 jobMs = -1;
  qint64 worstGap = 0;
  QObject::connect(&window.tasks(), &TaskRunner::workDone, [&]() {
    jobMs = meter.elapsed();
    worstGap = meter.worstGapSoFar();
  });
  ASSERT_TRUE(waitIdle(window));
  meter.stop();
  const qint64 applyMs = meter.elapsed() - jobMs;
  std::printf(
      "9M-point job %lld ms, worst event-loop gap %lld ms (ending at %lld ms), result applied in "
      "%lld ms\n",
      static_cast<long long>(jobMs), static_cast<long long>(worstGap),
      static_cast<long long>(meter.worstGapEnd()), static_cast<long long>(applyMs));
  EXPECT_GT(jobMs, 300) << "the job ran long enough to measure";
  // Typically 15-40 ms; on this VM the worker's first-touch page faults can hold the GUI thread
  // for up to ~100 ms now and then (seen 79-102 ms; 104-129 ms on a slow day, 160 ms with the
  // other tests running beside it), hence the margin: half the job's time, at least 150 ms. A
  // job run on the GUI thread would stall it for the whole job.
  EXPECT_LT(worstGap, std::max<qint64>(150, jobMs / 2))
      << "longest event-loop stall (ms) while the job ran";
}

TEST(MainWindow, ClosingDuringAJobStopsItFirst) {
  auto window = std::make_unique<MainWindow>();
  window->show();
  window->openFile(QString::fromStdString(writeScene(test::makeTempDir(), 20)));
  ASSERT_TRUE(waitIdle(*window));
  ASSERT_TRUE(window->compute());
  window.reset();  // must not crash or read freed memory (the ASan preset checks the latter)
  SUCCEED();
}

TEST(MainWindow, TheLogKeepsEveryMessageAndResetClearsAStaleOne) {
  MainWindow window;
  window.show();
  const std::string dir = test::makeTempDir();
  const std::string scene = writeScene(dir);
  ASSERT_TRUE(window.openFile(QString::fromStdString(scene)));
  ASSERT_TRUE(waitIdle(window));
  std::ofstream(dir + "/broken.ply") << "ply\nformat ascii 1.0\nelement vertex 3\n";
  window.openFile(QString::fromStdString(dir + "/broken.ply"));
  ASSERT_TRUE(waitIdle(window));
  ASSERT_TRUE(window.statusText().contains("broken.ply")) << window.statusText().toStdString();
  window.parameters().resetToDefaults();
  EXPECT_FALSE(window.statusText().contains("broken.ply")) << "a stale error stays on show";
  // The log still has every message, in order, each with its time.
  const QStringList lines = window.logText().split('\n');
  ASSERT_GE(lines.size(), 4);
  const QRegularExpression timed(QStringLiteral("^\\d\\d:\\d\\d:\\d\\d  "));
  for (const QString& line : lines) {
    EXPECT_TRUE(timed.match(line).hasMatch()) << line.toStdString();
  }
  const auto find = [&lines](const QString& text) {
    for (int i = 0; i < lines.size(); ++i) {
      if (lines[i].contains(text)) {
        return i;
      }
    }
    return -1;
  };
  EXPECT_GE(find(QStringLiteral("done in")), 0);
  EXPECT_GT(find(QStringLiteral("broken.ply")), find(QStringLiteral("done in")));
  EXPECT_GT(find(QStringLiteral("reset")), find(QStringLiteral("broken.ply")));
}

TEST(MainWindow, ExportSuggestsANameAndZoomToFitFramesTheCloud) {
  MainWindow window;
  window.show();
  const std::string dir = test::makeTempDir();
  const std::string scene = writeScene(dir);
  ASSERT_TRUE(window.openFile(QString::fromStdString(scene)));
  ASSERT_TRUE(waitIdle(window));
  const QFileInfo loaded(QString::fromStdString(scene));
  EXPECT_EQ(window.suggestedExportPath(),
            loaded.dir().filePath(loaded.completeBaseName() + "_lidarscope.ply"));
  std::ofstream(dir + "/few.xyz") << "x y z\n0 0 0\n1 0 0\n0 1 0\n";
  ASSERT_TRUE(window.openFile(QString::fromStdString(dir + "/few.xyz")));
  ASSERT_TRUE(waitIdle(window));
  EXPECT_TRUE(window.suggestedExportPath().endsWith("few_lidarscope.ply"))
      << "text keeps no typed fields: PLY instead";
  // Zoom to fit (Home): after flying far away, the camera frames the cloud again.
  ASSERT_TRUE(window.openFile(QString::fromStdString(scene)));
  ASSERT_TRUE(waitIdle(window));
  CloudScene& view = window.view().scene();
  vtkCamera* camera = view.renderer()->GetActiveCamera();
  view.lookAt({500.0, 500.0, 0.0}, 5.0);
  QAction* fit = nullptr;
  for (QAction* action : window.findChildren<QAction*>()) {
    if (action->text() == QStringLiteral("&Zoom to fit")) {
      fit = action;
    }
  }
  ASSERT_NE(fit, nullptr);
  EXPECT_EQ(fit->shortcut(), QKeySequence(Qt::Key_Home));
  fit->trigger();
  const core::Bounds bounds = window.loaded()->cloud->bounds();
  const Eigen::Vector3d low = bounds.min - window.loaded()->cloud->origin();
  const Eigen::Vector3d high = bounds.max - window.loaded()->cloud->origin();
  double focus[3];
  camera->GetFocalPoint(focus);
  for (int a = 0; a < 3; ++a) {
    EXPECT_GE(focus[a], low[a]) << "axis " << a;
    EXPECT_LE(focus[a], high[a]) << "axis " << a;
  }
  EXPECT_LT(camera->GetDistance(), 3.0 * (high - low).norm());
}

TEST(MainWindow, BadFileIsReportedAndTheCloudKept) {
  MainWindow window;
  window.show();
  const std::string dir = test::makeTempDir();
  window.openFile(QString::fromStdString(writeScene(dir)));
  ASSERT_TRUE(waitIdle(window));
  std::ofstream(dir + "/broken.pcd")
      << "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
         "WIDTH 5\nHEIGHT 1\nPOINTS 5\nDATA ascii\n1 2 3\n4 5\n";
  window.openFile(QString::fromStdString(dir + "/broken.pcd"));
  ASSERT_TRUE(waitIdle(window));
  EXPECT_TRUE(window.statusText().contains("broken.pcd")) << window.statusText().toStdString();
  ASSERT_NE(window.loaded(), nullptr);
  EXPECT_EQ(window.loaded()->cloud->size(), 30000U) << "the previous cloud stays";
}

TEST(MainWindow, ARadiusTheModelDoesNotFitIsComputedAndTheChoiceRemembered) {
  {
    MainWindow window;
    window.show();
    ASSERT_TRUE(openScene(window));
    core::AnalysisSettings settings = window.parameters().analysisSettings();
    settings.supportRadius = 0.7;
    window.parameters().setAnalysisSettings(settings);
    // The features are computed at 0.7 m; without dialogs the thresholds classify, and the
    // status line says why.
    ASSERT_TRUE(window.compute());
    ASSERT_TRUE(waitIdle(window));
    ASSERT_NE(window.analysis(), nullptr) << window.statusText().toStdString();
    EXPECT_EQ(window.analysis()->settings.supportRadius, 0.7);
    EXPECT_TRUE(window.parameters().thresholdsChoice()->isChecked());
    EXPECT_TRUE(window.statusText().contains("radius 0.7 m, model trained at 0.4 m"))
        << window.statusText().toStdString();
    EXPECT_TRUE(window.statusText().contains("thresholds")) << window.statusText().toStdString();
    window.close();  // saves the session
  }
  // The next start has the radius and the thresholds that go with it: Compute works at once.
  MainWindow next;
  next.show();
  EXPECT_EQ(next.parameters().analysisSettings().supportRadius, 0.7);
  EXPECT_TRUE(next.parameters().thresholdsChoice()->isChecked());
  ASSERT_TRUE(openScene(next));
  ASSERT_TRUE(next.compute());
  ASSERT_TRUE(waitIdle(next));
  EXPECT_NE(next.analysis(), nullptr);
  QSettings().remove("classifier");
  QSettings().remove("analysis");
}

TEST(MainWindow, TheScreenshotDialogStartsFromTheViewAndPointsScaleWithTheImage) {
  ScreenshotDialog dialog(QSize(600, 400));
  EXPECT_EQ(dialog.imageSize(), QSize(1200, 800)) << "twice the view, its shape";
  dialog.widthBox()->setValue(1800);
  EXPECT_EQ(dialog.imageSize(), QSize(1800, 1200));
  EXPECT_DOUBLE_EQ(dialog.scaleBox()->value(), 3.0);
  dialog.scaleBox()->setValue(1.0);
  EXPECT_EQ(dialog.imageSize(), QSize(600, 400));

  MainWindow window;
  window.resize(1280, 800);
  window.show();
  ASSERT_TRUE(openScene(window));
  const std::string dir = test::makeTempDir();
  const int w = window.view().width();
  const int h = window.view().height();
  const auto coverage = [&](const std::string& name, int scale) {
    window.saveScreenshot(QString::fromStdString(dir + "/" + name), w * scale, h * scale);
    const RgbImage image = readPng(dir + "/" + name);
    const std::uint8_t* background = image.rgb.data();  // a corner: no points there
    std::size_t inked = 0;
    for (std::size_t p = 0; p < image.rgb.size(); p += 3) {
      inked += std::equal(background, background + 3, image.rgb.data() + p) ? 0 : 1;
    }
    return static_cast<double>(inked) / static_cast<double>(image.rgb.size() / 3);
  };
  const float pointSize = window.view().scene().pointSize();
  const double single = coverage("x1.png", 1);
  const double twice = coverage("x2.png", 2);
  EXPECT_GT(twice, 0.7 * single) << "the points keep their share of the picture at 2x";
  EXPECT_EQ(window.view().scene().pointSize(), pointSize) << "the view's own size comes back";
}

TEST(MainWindow, ExportsFieldsAndScreenshots) {
  MainWindow window;
  window.show();
  const std::string dir = test::makeTempDir();
  window.openFile(QString::fromStdString(writeScene(dir)));
  ASSERT_TRUE(waitIdle(window));
  window.compute();
  ASSERT_TRUE(waitIdle(window));
  window.exportCloud(QString::fromStdString(dir + "/labelled.pcd"));
  const core::PointCloud exported = core::io::readCloud(dir + "/labelled.pcd").cloud;
  for (const char* field : {"class", "confidence", "component", "planarity"}) {
    EXPECT_NE(exported.findField(field), nullptr) << field;
  }
  // LAZ with a choice of fields: the classes also land in the LAS classification field.
  ExportChoices some;
  some.fields = QStringList{QStringLiteral("class"), QStringLiteral("confidence")};
  window.exportCloud(QString::fromStdString(dir + "/labelled.laz"), some);
  const core::PointCloud laz = core::io::readCloud(dir + "/labelled.laz").cloud;
  ASSERT_EQ(laz.size(), exported.size());
  ASSERT_EQ(laz.fields().size(), 3U) << "class, confidence and classification";
  const auto* classes = laz.field("class").data<std::uint8_t>();
  const auto* codes = laz.field("classification").data<std::uint8_t>();
  const auto& names = window.analysis()->classes().names;
  const auto map = core::io::LasClassMap::defaults();
  for (std::size_t i = 0; i < laz.size(); ++i) {
    ASSERT_EQ(codes[i],
              classes[i] < names.size() ? map.codeFor(names[classes[i]]) : map.codeFor("unknown"));
  }
  window.saveScreenshot(QString::fromStdString(dir + "/shot.png"), 640, 360);
  const RgbImage shot = readPng(dir + "/shot.png");
  EXPECT_EQ(shot.width, 640);
  EXPECT_EQ(shot.height, 360);
  window.saveScreenshot(QString::fromStdString(dir + "/bad.png"), 5, 5);
  EXPECT_TRUE(window.statusText().contains("16..16384")) << window.statusText().toStdString();
}

}  // namespace
}  // namespace lidarscope::ui
