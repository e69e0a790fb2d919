// SPDX-License-Identifier: MIT
#pragma once
// tessera::gui::TransferFunctionEditor - the transfer-function panel: presets (with thumbnails), the
// opacity curve over the HU histogram, the colour bar under it on the same axis, a shift slider that
// moves the whole function along the axis, and the (collapsible) gradient-opacity curve.
//
// The editor holds the committed transfer function; it does not own the undo history. Every finished
// user edit emits edited(before, after, what) once (a drag, a numeric entry, a deletion, one shift-slider
// drag, a preset), so the main window can push one QUndoCommand whose undo / redo call
// setTransferFunction(), which emits nothing. previewChanged() follows every change of what the editor
// shows, live while dragging and once more with the final function before edited(), so a view that
// only listens to previewChanged() is always current.
// A preset also carries shading and a blend mode, which are the main window's: presetApplied() comes
// first, then previewChanged() and edited() (when the function changed), so the window can fold the
// appearance into the same undo step. setAppearance() tells the editor what "Save preset..." stores.
// The HU axis is shared by the curve and the colour bar: the wheel zooms about the cursor, Shift+wheel
// and the middle button pan, the range boxes and "Fit" set it.
#include <QFutureWatcher>
#include <QWidget>

#include <memory>
#include <optional>
#include <utility>

#include "app/gui/Histogram.h"
#include "app/gui/PresetLibrary.h"
#include "app/gui/PresetThumbnails.h"
#include "app/gui/TfMetaTypes.h"
#include "core/render/RenderSettings.h"
#include "core/transfer/TransferFunction.h"
#include "core/volume/Volume.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;
class QToolButton;

namespace tessera::gui {

class ColorMapBar;
class OpacityCurveWidget;

class TransferFunctionEditor : public QWidget {
  Q_OBJECT
 public:
  explicit TransferFunctionEditor(QWidget* parent = nullptr);
  ~TransferFunctionEditor() override;

  // No signal. Ends any drag in progress.
  void setTransferFunction(const transfer::TransferFunction& tf);
  const transfer::TransferFunction& transferFunction() const { return tf_; }

  // The histograms drawn behind the curves (an empty gradient histogram: none). The first histogram,
  // and one with another value range, fits the axis to the data.
  void setVolumeHistogram(const Histogram& values, const Histogram& gradientMagnitude = {});
  // Computes both histograms off the GUI thread and renders the preset thumbnails of this volume;
  // nullptr clears the histograms (thumbnails show the phantom).
  void setVolume(std::shared_ptr<const volume::Volume> volume);
  // The data unit on the axes: "HU" (the default) for CT, "" for uncalibrated MR intensities.
  void setUnit(const QString& unit);
  // The volume's modality ("CT", "MR", or "" when unknown): the preset list offers that modality's
  // presets and those for any (an MR preset on HU data only misleads); unknown offers all.
  void setModality(const QString& modality);
  QString modality() const { return modality_; }
  // Shading and blend mode that "Save preset..." stores with the function.
  void setAppearance(const render::Appearance& appearance);

  // The visible part of the HU axis (the curve and the colour bar).
  void setViewRange(double lo, double hi);
  std::pair<double, double> viewRange() const;
  void fitViewToData();
  void fitViewToTransferFunction();

  PresetLibrary& presetLibrary() { return library_; }
  PresetThumbnails& thumbnails() { return thumbnails_; }
  // Rebuilds the preset list from the library's folders.
  void reloadPresets();
  // As if chosen in the list; false when there is no such preset.
  bool applyPreset(const QString& idOrName);
  void applyPreset(const Preset& preset);
  // The part of "Save preset..." after the dialogs: saves the current function as a user preset and
  // selects it. On failure returns false and sets *error (the message names the file).
  bool savePreset(const QString& name, QString* error = nullptr);

  // The parts, for the main window's layout decisions and for tests.
  OpacityCurveWidget* opacityCurve() const { return curve_; }
  ColorMapBar* colorBar() const { return bar_; }
  OpacityCurveWidget* gradientCurve() const { return gradient_; }
  QSlider* shiftSlider() const { return shift_; }
  QComboBox* presetBox() const { return presets_; }
  // The slider's step in data units.
  double shiftUnit() const { return shiftUnit_; }
  void setGradientSectionExpanded(bool expanded);

 signals:
  void previewChanged(const tessera::transfer::TransferFunction& tf);
  void edited(const tessera::transfer::TransferFunction& before,
              const tessera::transfer::TransferFunction& after, const QString& what);
  void presetApplied(const tessera::gui::Preset& preset);

 private:
  void buildLayout();
  void connectViews();
  void commit(const transfer::TransferFunction& after, const QString& what);
  void preview(const transfer::TransferFunction& tf);
  void showFunction(const transfer::TransferFunction& tf);
  void requestViewRange(double lo, double hi);
  void requestGradientRange(double lo, double hi);
  void updateShiftRange();
  void shiftMoved(int value);
  void shiftReleased();
  void updatePresetSelection();
  void requestThumbnails();
  void thumbnailReady(const QString& key, const QImage& image);
  void presetActivated(int index);
  void savePresetInteractively();
  std::pair<double, double> dataRange() const;

  transfer::TransferFunction tf_;
  std::optional<transfer::TransferFunction> shiftBase_;  // the function when the slider drag began
  std::optional<render::Appearance> appearance_;
  std::optional<Histogram> histogram_;
  PresetLibrary library_;
  QString modality_;
  PresetThumbnails thumbnails_;
  QFutureWatcher<std::pair<Histogram, Histogram>> histogramJob_;

  QComboBox* presets_ = nullptr;
  QPushButton* save_ = nullptr;
  QLabel* presetWarning_ = nullptr;
  OpacityCurveWidget* curve_ = nullptr;
  ColorMapBar* bar_ = nullptr;
  QSlider* shift_ = nullptr;
  QLabel* shiftLabel_ = nullptr;
  QCheckBox* log_ = nullptr;
  QCheckBox* sqrt_ = nullptr;
  QDoubleSpinBox* rangeLo_ = nullptr;
  QDoubleSpinBox* rangeHi_ = nullptr;
  QToolButton* fit_ = nullptr;
  QToolButton* gradientHeader_ = nullptr;
  QToolButton* gradientClear_ = nullptr;
  QWidget* gradientSection_ = nullptr;
  OpacityCurveWidget* gradient_ = nullptr;
  double shiftUnit_ = 1.0;
};

}  // namespace tessera::gui
