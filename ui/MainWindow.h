#pragma once
// The application window: dataset browser, 3-D view, parameters, inspector, progress with
// Cancel, export. Every long task runs through the TaskRunner; the GUI thread only swaps results
// in and draws.

#include <QMainWindow>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/classify/Evaluation.h"
#include "core/classify/LabelMap.h"
#include "core/index/PointHierarchy.h"
#include "core/objects/Objects.h"
#include "core/objects/ObstacleMap.h"
#include "core/playback/StreamingClassifier.h"
#include "core/scale/ScaleSelection.h"
#include "ui/Analysis.h"
#include "ui/EllipsoidControls.h"
#include "ui/ExportDialog.h"
#include "ui/ParametersPanel.h"
#include "ui/render/PointColoring.h"

class QComboBox;
class QDialog;
class QUndoStack;
class QPlainTextEdit;
class QDockWidget;
class QDoubleSpinBox;
class QFileSystemModel;
class QLabel;
class QListWidget;
class QMenu;
class QProgressBar;
class QTimer;
class QPushButton;
class QTreeView;

namespace lidarscope::ui {

class CloudView;
class ColorScalePanel;
class ConfusionView;
class FramePlayback;
class FramesPanel;
class EllipsoidControls;
class HierarchyBuilder;
class ObjectsPanel;
class PlaybackController;
class PlaybackPanel;
class PlotsPanel;
class ParametersPanel;
class TaskRunner;

/// What Analysis > Train a classifier asks for.
struct TrainRequest {
  std::string classColumn = "geometric";  ///< of the class table beside the cloud
  core::ModelKind kind = core::ModelKind::Mixtures;
  std::size_t strips = 4;  ///< cross-validation strips of the cloud
};

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  /// Starts loading `path` in the background (false when another task runs).
  /// `keepCamera`: seen from where the last cloud was (the next frame of a sequence), its hidden
  /// labels and colour ranges kept.
  bool openFile(const QString& path, bool keepCamera = false);
  /// Uses the model in `path` (mixtures or forest, from `lidarscope-cli train`) for Compute;
  /// false, with the reason shown, for a bad file or a model trained on per-point scales (the
  /// window classifies voxels). The previous model stays on failure.
  bool loadModelFile(const QString& path);
  /// Reopens the cloud of the last session (the most recent file, if it still exists) with the
  /// colouring it was shown in. False when there is none.
  bool restoreLastSession();
  /// Starts features + classes with the panel's parameters.
  bool compute();
  /// Analysis > Score against labels: the computed classes against the cloud's `label` field
  /// through the class column of the table beside the cloud whose classes are the classifier's
  /// (Oakland's geometric), as `eval` scores them: a confusion matrix and per-class F1 in a
  /// window of their own. False, with the reason shown, without classes, labels or such a table.
  bool scoreAgainstLabels();
  /// The scores' view (null before the first scoring).
  const ConfusionView* scoresView() const { return m_scoresView; }
  /// Analysis > Train a classifier: trains request.kind on the loaded cloud's labels through the
  /// table column request.classColumn (a worker job), cross-validated over request.strips strips
  /// of the cloud, and shows the cross-validated scores with Use and Save. A forest trains at
  /// its default radii (0.2 m first), the mixtures at the panel's settings.
  bool trainFromLabels(const TrainRequest& request);
  /// The model trained last (null before): Use makes it the classifier and computes again.
  const core::ClassifierModel* trainedModel() const { return m_trained ? &*m_trained : nullptr; }
  bool useTrainedModel();
  bool saveTrainedModel(const QString& path);
  /// Starts per-point scale selection (Mitra with dampening and the refinement, sensor noise
  /// `noise` metres, remembered as the next default); the shown cloud gains scale_radius,
  /// scale_k, curvature, density, ... and is coloured by the radius.
  bool selectScales(double noise);
  /// The sensor noise the last selection used (settings), 5 cm before any.
  double scaleNoise() const;
  /// Starts an NDT map of the shown cloud (octree or grid, smallest cell `cell` metres) and draws
  /// its cells as ellipsoids coloured by class; cell <= 0 hides them.
  bool showNdtCells(double cell = 0.5, bool octree = true);
  /// Times the support-region methods on the current grid over `radii` (default 0.1..1.0 m,
  /// those the voxel size allows) and plots time and reads per voxel, reuse and the gap
  /// histograms (Lalonde et al.'s figures; the same table as lidarscope-cli bench-support).
  bool benchmarkSupport(std::vector<double> radii = {});
  /// Cross-validated accuracy of the NDT maps against OctoMap on the shown cloud, the sensor at
  /// `origin` (world frame; default the file's viewpoint), and plots ROC, accuracy and precision
  /// per model and cell size.
  bool evaluateNdt(std::vector<double> cells = {0.5, 1.0, 2.0}, int folds = 10,
                   std::optional<Eigen::Vector3d> origin = std::nullopt);
  /// Analysis > Find objects: poles, trunks, branches, wires and facades from the computed classes
  /// with the Objects dock's rules (a worker job; the obstacle map too when shown). Their models
  /// are drawn over the points, listed in the dock, and the shown cloud gains the object and
  /// object_kind fields. Found again whenever the classes change. False, with the reason shown,
  /// before Compute.
  bool findObjects();
  /// Shows (a worker job) or hides the obstacle map for the Objects dock's vehicle.
  bool showObstacleMap(bool shown);
  /// Frames and highlights object `id` (its model, its bounds), selects its row and describes it
  /// in the inspector; nullopt clears the highlight.
  void selectObject(std::optional<std::uint32_t> id);
  /// The objects found last (null before, or once the classes they came from changed).
  const core::ObjectExtraction* objects() const { return m_objects.get(); }
  const core::ObstacleMap* obstacleMap() const { return m_obstacleMap.get(); }
  ObjectsPanel& objectsPanel() { return *m_objectsPanel; }
  /// The objects as CSV, or GeoJSON by a .geojson/.json extension (world coordinates, the cloud's
  /// CRS named). False, with the reason shown.
  bool exportObjects(const QString& path);
  /// The obstacle map as PNG, ESRI ASCII grids (.asc, and the states beside) or OctoMap (.bt), or
  /// its occupied voxels with their classes as a cloud (.las, .laz, .ply, .pcd).
  bool exportObstacleMap(const QString& path);
  /// Streams the loaded cloud in acquisition order at `rate` points/s through incremental
  /// features and classes; the view shows the points as they arrive, the plots the latency.
  bool startPlayback(double rate = 100000.0,
                     core::SupportMethod method = core::SupportMethod::Incremental,
                     bool adaptiveChunks = false);
  /// Ends the playback and shows the whole cloud again.
  void stopPlayback();
  /// Plays the loaded cloud's folder as frames (one file each, in name order) from the loaded
  /// one at `frameRate` Hz, each classified by the model on its own (continues a paused one).
  bool startFramePlayback(double frameRate = 10.0);
  void pauseFramePlayback();
  void stopFramePlayback();
  /// Page Down / Page Up: the playing sequence's next or previous frame, else the next or
  /// previous file of the loaded cloud's folder.
  void stepFrame(int delta);
  FramePlayback* framePlayback() { return m_framePlayback.get(); }
  FramesPanel& framesPanel() { return *m_framesPanel; }
  /// Draws NDT cells or voxel covariances as ellipsoids (NDT in the background); source None hides
  /// them. The toolbar's sigma and colour apply.
  bool showEllipsoids(const EllipsoidRequest& request);
  EllipsoidControls& ellipsoidControls() { return *m_ellipsoidControls; }
  /// Writes the shown cloud with every computed field (format by extension). Synchronous.
  /// Writes the shown cloud with every field (classes into the LAS classification field for
  /// .las/.laz), or with the choices of the export dialog.
  void exportCloud(const QString& path);
  void exportCloud(const QString& path, const ExportChoices& choices);
  void saveScreenshot(const QString& path, int width, int height, bool transparent = false);
  void setColorBy(const QString& field);
  /// At most this many points drawn (0: every point); remembered for the next session unless
  /// `remember` is false (a command-line choice). Above it the view draws by level of detail
  /// once the cloud's hierarchy is built.
  void setPointBudget(std::size_t points, bool remember = true);
  /// View > Reset layout: the docks where a first start puts them, the window at its default size.
  void resetLayout();
  QUndoStack& undoStack() { return *m_undo; }
  /// The view's right-click menu for `point` (the one under the mouse, if any): inspect it, frame
  /// it, hide its class, show every class, zoom to fit. The caller owns the menu.
  QMenu* viewMenuFor(std::optional<std::size_t> point);
  std::size_t pointBudget() const;

  // For tests and scripting.
  TaskRunner& tasks() { return *m_tasks; }
  PlotsPanel& plots() { return *m_plots; }
  PlaybackController* playback() { return m_playback.get(); }
  PlaybackPanel& playbackPanel() { return *m_playbackPanel; }
  ParametersPanel& parameters() { return *m_parameters; }
  CloudView& view() { return *m_view; }
  const LoadedCloud* loaded() const { return m_loaded ? &*m_loaded : nullptr; }
  const Analysis* analysis() const { return m_analysis ? &*m_analysis : nullptr; }
  QString infoText() const;
  QString inspectorText() const;
  QString statusText() const;
  /// What File > Export cloud offers first: beside the loaded file, NAME_lidarscope.EXT.
  QString suggestedExportPath() const;
  /// Every message of the session, one a line with its time (View > Log).
  QString logText() const;
  /// The status bar's drawn-points summary ("1,000,000 of 20,000,000 points drawn ...").
  QString detailText() const;
  /// The view's hierarchy of the shown cloud is built (or the cloud needs none).
  bool viewIndexed() const;
  /// Shows or hides one class (index as in the classes' names; kUnknownClass for unknown): one
  /// Edit > Undo step.
  void setClassShown(std::uint8_t label, bool shown);
  /// Shows or hides the points whose `field` has `value` (a label code; the classifier's class
  /// field goes to setClassShown): one Edit > Undo step. Hidden until shown again, whatever the
  /// colouring; opening another cloud shows every label again.
  void setCategoryShown(const std::string& field, std::int64_t value, bool shown);
  bool categoryShown(const std::string& field, std::int64_t value) const;
  /// A click on the legend's entry: hides its category, or shows it again.
  void toggleLegendEntry(std::size_t entry);
  /// Every hidden class and label shown again (one undo step).
  void showEveryPoint();
  ColorScalePanel& colorScale() { return *m_colorScalePanel; }
  QString colorBy() const;
  /// The legend entries of the current colouring (tests).
  std::vector<std::string> legendEntries() const;
  int featureRuns() const { return m_featureRuns; }
  void inspectPoint(std::optional<std::size_t> point);

 protected:
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;
  void closeEvent(QCloseEvent* event) override;

 private:
  /// The docks' version in a saved layout: raised whenever a dock is added or removed.
  static constexpr int kLayoutVersion = 3;
  void buildMenus();
  void buildDocks();
  /// What classifies when the model was trained at other settings than the parameters'.
  enum class MismatchChoice { Thresholds, ModelAnyway, LoadModel, Cancel };
  /// Asks (a dialog; the thresholds under LIDARSCOPE_NO_DIALOGS); `why` names the difference.
  MismatchChoice chooseForMismatchedModel(const QString& why);
  /// What playback and frames classify with: the loaded model when it is mixtures, else the
  /// bundled mixtures (a forest reads the whole grid at several radii); null after an error
  /// naming `what`.
  const core::MixtureModel* streamingMixtures(const QString& what);
  /// What the status says after starting to play: which mixtures, when not the loaded model.
  QString streamingNote() const;
  /// A forest's voxel, first radius and minimum support into the panel (its radii are the model's).
  void adoptForestSettings();
  /// The training dialog: the class column, the classifier, the strips; nullopt when cancelled.
  std::optional<TrainRequest> askTrainRequest();
  /// The scores window showing `evaluation`; `offerModel` shows Use and Save for m_trained.
  void showScores(const core::Evaluation& evaluation, const QString& source, bool offerModel);
  /// File > Load classifier model: a file dialog, then loadModelFile; false if none was loaded.
  bool loadModelFromDialog();
  /// File > Export cloud: the file dialog (starting at `suggested`), the fields dialog, the export.
  void exportFromDialog(const QString& suggested);
  /// The size a window opens at: 1400 x 900 within the screen.
  QSize defaultSize() const;
  /// The parameters' dock as tall and wide as its panel asks (Compute in view on 1280 x 800),
  /// the inspector's tabs the rest: the first start's and Reset layout's split.
  void applyDefaultDockSizes();
  /// The Objects dock's requests (find, select, the map, exports) and the refresh after a change
  /// of the classes.
  void connectObjectsPanel();
  /// The classes changed (Compute, a threshold): the objects and map they made are dropped, and
  /// found again shortly (a threshold dragged on restarts the wait) if they were shown.
  void objectsOutdated();
  /// Finds the objects or builds the map again, as the dock shows them, when no task runs.
  void refreshObjects();
  /// Re-colours the view; `preferred` becomes the colour field when the cloud has it.
  void recolor(const QString& preferred = QString());
  void reclassifyNow();
  void showError(const QString& what, const QString& message);
  /// The status line's message, kept in the log with its time.
  void say(const QString& message);
  void rememberRecent(const QString& path);
  /// Makes `loaded` the cloud shown, the last cloud's analysis and views gone (kept camera: the
  /// next frame of a sequence).
  void showLoaded(LoadedCloud loaded, bool keepCamera);
  /// Roots the file tree at `path`'s folder and selects it.
  void showInFileTree(const QString& path);
  void refreshRecentMenu();
  void loadSettings();
  void saveSettings() const;
  const core::PointCloud* shownCloud() const;
  /// The shown cloud as shared data a worker may read.
  std::shared_ptr<const core::PointCloud> sharedShownCloud() const;
  /// Scales and colours the built ellipsoids as the toolbar says.
  void restyleEllipsoids();
  /// Shows a dock of the bottom area (the plots, the objects) at two fifths of the window's height.
  void showBelowView(QDockWidget* dock);
  /// Draws a playback frame: the arrived points in their classes, the latency curve.
  void showPlaybackFrame();
  /// Shows the frame sequence's latest frame as the loaded cloud, in its classes.
  void showPlayedFrame();
  /// Support sphere, normal and convergence trace of a picked point after scale selection.
  void inspectScale(std::size_t point);
  /// Shows `cloud` in the view with the loaded cloud's hierarchy (every shown cloud shares the
  /// loaded one's positions).
  void showCloud(std::shared_ptr<const core::PointCloud> cloud, bool keepCamera = false);
  /// Starts the hierarchy of the loaded cloud when it is above the point budget.
  void indexForView();
  void showDetailStatus();
  void buildPointBudgetMenu(QMenu* view);
  /// The classes the view draws (all by default): one checkable action each, shared by
  /// View > Show classes and the buttons under the Parameters panel.
  QList<QAction*> classFilterActions();
  void buildClassFilterMenu(QMenu* view);
  /// Hides the points of the unticked classes and the hidden labels (after each Compute and
  /// reclassification).
  void applyVisibilityFilter();
  /// The filter, the legend's hidden marks and a new frame, after a change of what is hidden.
  void applyVisibility();
  /// Dims the legend's entries that are hidden.
  void markLegendHidden();
  void syncClassActions(std::uint8_t label, bool shown);
  bool anyHidden() const;
  /// The Colour scale panel's edits recolour; the palette remembered.
  void connectColorScale();
  /// How `by` is coloured: the range chosen for it (none: 2..98 %) and the palette.
  ColorScale colorScaleOf(const std::string& by) const;
  /// A finished edit of the Colour scale panel: recolour with it, remembered for the field.
  void chooseColorRange(std::optional<std::pair<double, double>> range);

  CloudView* m_view;
  ParametersPanel* m_parameters;
  TaskRunner* m_tasks;
  QLabel* m_info;
  QLabel* m_inspector;
  QComboBox* m_colorBy;
  QDoubleSpinBox* m_pointSize;
  QProgressBar* m_progress;
  QPushButton* m_cancel;
  QLabel* m_status;
  QPlainTextEdit* m_log;
  QLabel* m_detailStatus;
  HierarchyBuilder* m_hierarchyBuilder;
  std::shared_ptr<const core::PointHierarchy> m_hierarchy;  ///< of the loaded cloud's positions
  const core::PointCloud* m_indexing = nullptr;  ///< the loaded cloud the builder indexes
  std::vector<std::uint8_t> m_hiddenClasses;     ///< class labels View > Show classes hides
  /// The hidden values of the cloud's label fields (a click on the legend).
  std::map<std::string, std::vector<std::int64_t>> m_hiddenCategories;
  /// The colour range chosen per field of this cloud; the palette of every continuous colouring.
  std::map<std::string, std::pair<double, double>> m_colorRanges;
  Palette m_palette = Palette::Viridis;
  ColorScalePanel* m_colorScalePanel;
  QListWidget* m_samples;
  QTreeView* m_files;
  QFileSystemModel* m_fileModel = nullptr;
  QMenu* m_recentMenu = nullptr;
  EllipsoidControls* m_ellipsoidControls;
  /// The ellipsoids last built (sigma 1, class colours), restyled without a rebuild.
  std::shared_ptr<const std::vector<Ellipsoid>> m_ellipsoidBase;
  EllipsoidSource m_ellipsoidSource = EllipsoidSource::None;
  PlotsPanel* m_plots;
  QDockWidget* m_plotsDock;
  PlaybackPanel* m_playbackPanel;
  FramesPanel* m_framesPanel;
  std::unique_ptr<FramePlayback> m_framePlayback;
  QDockWidget* m_playbackDock;
  std::unique_ptr<PlaybackController> m_playback;
  /// After scale selection: the cloud it ran on and a probe for picked points.
  std::shared_ptr<const core::PointCloud> m_scaledCloud;
  std::shared_ptr<const core::ScaleProbe> m_scaleProbe;

  std::optional<LoadedCloud> m_loaded;
  std::optional<Analysis> m_analysis;
  QDialog* m_scoresDialog = nullptr;
  ConfusionView* m_scoresView = nullptr;
  QPushButton* m_useTrained = nullptr;
  QPushButton* m_saveTrained = nullptr;
  std::optional<core::ClassifierModel> m_trained;
  std::optional<core::ClassifierModel> m_model;
  std::optional<core::MixtureModel> m_bundledMixtures;  ///< loaded when first played with
  QString m_modelError;
  int m_featureRuns = 0;
  QString m_restoreColorBy;    ///< colouring of the last session, applied once its cloud is loaded
  QByteArray m_defaultLayout;  ///< the docks as built, before a session's layout is restored
  QUndoStack* m_undo;          ///< Edit > Undo / Redo of the panel's values
  ParametersPanel::State m_parametersShown;  ///< what the last undo step left in the panel
  std::optional<std::size_t> m_lastPick;     ///< the point picked before, for the distance to it
  /// The loaded cloud's first colouring, made by the loading worker: recolor() takes it once.
  std::shared_ptr<std::pair<std::string, PointColors>> m_precomputedColors;
  std::vector<std::string> m_legendEntries;
  ObjectsPanel* m_objectsPanel;
  QDockWidget* m_objectsDock;
  std::shared_ptr<const core::ObjectExtraction> m_objects;
  std::shared_ptr<const core::ObstacleMap> m_obstacleMap;
  bool m_objectsShown = false;         ///< found by the user: found again when the classes change
  bool m_objectsRefreshDue = false;    ///< the wait ended while a task ran: refresh when idle
  QTimer* m_objectsRefresh = nullptr;  ///< the wait after a change of the classes
};

}  // namespace lidarscope::ui
