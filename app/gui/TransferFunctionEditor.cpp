// SPDX-License-Identifier: MIT
#include "app/gui/TransferFunctionEditor.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QSlider>
#include <QStyle>
#include <QToolButton>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>
#include <cmath>

#include "app/gui/ColorMapBar.h"
#include "app/gui/OpacityCurveWidget.h"
#include "core/util/Error.h"

namespace tessera::gui {
namespace {

constexpr int kPresetIndexRole = Qt::UserRole;    // index into PresetLibrary::presets(), -1 for "Custom"
constexpr int kPresetKeyRole = Qt::UserRole + 1;  // PresetThumbnails::keyOf
constexpr int kIconSize = 40;

transfer::TransferFunction shifted(transfer::TransferFunction tf, double delta) {
  for (auto& p : tf.opacity) p.x += delta;
  for (auto& p : tf.color) p.x += delta;
  return tf;
}

// The smallest power of ten that keeps about 1000 steps across span, at most 1 (whole HU for CT).
double quantumFor(double span) {
  return std::min(1.0, std::pow(10.0, std::floor(std::log10(std::max(span, 1e-9) / 1000.0))));
}

QString signedValue(double v, const QString& unit) {
  return (v > 0   ? QStringLiteral("+")
          : v < 0 ? QString()
                  : QStringLiteral("\u00b1")) +
         QString::number(v, 'g', 6) + QLatin1Char(' ') + unit;
}

}  // namespace

TransferFunctionEditor::TransferFunctionEditor(QWidget* parent) : QWidget(parent) {
  registerTfMetaTypes();
  buildLayout();
  connectViews();
  reloadPresets();
  updateShiftRange();
  fitViewToData();
}

TransferFunctionEditor::~TransferFunctionEditor() {
  histogramJob_.waitForFinished();
}

// --- layout --------------------------------------------------------------------------------------

void TransferFunctionEditor::buildLayout() {
  presets_ = new QComboBox(this);
  presets_->setObjectName(QStringLiteral("presets"));
  presets_->setIconSize(QSize(kIconSize, kIconSize));
  presets_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  presets_->setMinimumContentsLength(12);
  presets_->setToolTip(tr("Transfer-function presets (built-in, then your own)"));
  save_ = new QPushButton(tr("Save preset\u2026"), this);
  save_->setToolTip(tr("Save the current transfer function, shading and blend mode as a preset of your own"));
  presetWarning_ = new QLabel(this);
  const int iconPx = style()->pixelMetric(QStyle::PM_SmallIconSize);
  presetWarning_->setPixmap(style()->standardIcon(QStyle::SP_MessageBoxWarning).pixmap(iconPx, iconPx));
  presetWarning_->hide();

  curve_ = new OpacityCurveWidget(this);
  curve_->setObjectName(QStringLiteral("opacityCurve"));
  curve_->setAxisLabelsVisible(false);  // the colour bar under it carries the HU labels
  curve_->setEmptyValue(0.0, tr("No opacity points: everything is transparent.\nClick to add a point."));
  bar_ = new ColorMapBar(this);
  bar_->setObjectName(QStringLiteral("colorBar"));

  shift_ = new QSlider(Qt::Horizontal, this);
  shift_->setObjectName(QStringLiteral("shift"));
  shift_->setToolTip(tr("Move the whole transfer function along the axis (one undo step per drag)"));
  shiftLabel_ = new QLabel(this);
  shiftLabel_->setMinimumWidth(fontMetrics().horizontalAdvance(QStringLiteral("+0000 HU")));
  shiftLabel_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
  log_ = new QCheckBox(tr("Log"), this);
  log_->setChecked(true);
  log_->setToolTip(tr("Logarithmic histogram: small peaks (bone, contrast) stay visible next to air"));
  sqrt_ = new QCheckBox(tr("\u221a opacity"), this);
  sqrt_->setObjectName(QStringLiteral("sqrtOpacity"));
  sqrt_->setToolTip(tr(
      "Square-root opacity axis: spreads the low opacities of soft tissue (0.01 .. 0.05) for fine tuning"));

  rangeLo_ = new QDoubleSpinBox(this);
  rangeHi_ = new QDoubleSpinBox(this);
  for (QDoubleSpinBox* box : {rangeLo_, rangeHi_}) {
    box->setRange(-1e7, 1e7);
    box->setDecimals(0);
    box->setKeyboardTracking(false);
    box->setSuffix(QStringLiteral(" HU"));
    box->setButtonSymbols(QAbstractSpinBox::NoButtons);
    box->setAlignment(Qt::AlignRight);
  }
  rangeLo_->setToolTip(tr("Left end of the axis (the wheel over the plot zooms, Shift+wheel pans)"));
  rangeHi_->setToolTip(tr("Right end of the axis"));
  fit_ = new QToolButton(this);
  fit_->setText(tr("Fit"));
  fit_->setPopupMode(QToolButton::MenuButtonPopup);
  fit_->setToolTip(tr("Show the whole data range"));
  auto* fitMenu = new QMenu(fit_);
  fitMenu->addAction(tr("Data range"), this, &TransferFunctionEditor::fitViewToData);
  fitMenu->addAction(tr("Transfer function"), this, &TransferFunctionEditor::fitViewToTransferFunction);
  fitMenu->addAction(tr("CT range (-1024 .. 3071 HU)"), this, [this] { setViewRange(-1024.0, 3071.0); });
  fit_->setMenu(fitMenu);

  gradientHeader_ = new QToolButton(this);
  gradientHeader_->setObjectName(QStringLiteral("gradientHeader"));
  gradientHeader_->setCheckable(true);
  gradientHeader_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  gradientHeader_->setAutoRaise(true);
  gradientHeader_->setArrowType(Qt::RightArrow);
  gradientHeader_->setToolTip(
      tr("Opacity factor over the gradient magnitude: keeps edges, hides uniform regions"));
  gradientClear_ = new QToolButton(this);
  gradientClear_->setText(tr("Off"));
  gradientClear_->setToolTip(tr("Remove every gradient-opacity point (factor 1 everywhere)"));
  gradientSection_ = new QWidget(this);
  gradient_ = new OpacityCurveWidget(gradientSection_);
  gradient_->setObjectName(QStringLiteral("gradientCurve"));
  gradient_->setUnit(QStringLiteral("HU/mm"));
  gradient_->setNames(tr("gradient-opacity point"), tr("factor"));
  gradient_->setEmptyValue(1.0, tr("Not used: the factor is 1 everywhere.\nClick to add a point."));
  gradient_->setViewRange(0.0, 500.0);
  gradient_->setMinimumHeight(110);
  auto* gradientLayout = new QVBoxLayout(gradientSection_);
  gradientLayout->setContentsMargins(0, 0, 0, 0);
  gradientLayout->addWidget(gradient_);
  gradientSection_->hide();

  auto* top = new QHBoxLayout;
  top->addWidget(presets_, 1);
  top->addWidget(presetWarning_);
  top->addWidget(save_);

  auto* controls = new QGridLayout;
  controls->setHorizontalSpacing(6);
  controls->addWidget(new QLabel(tr("Shift"), this), 0, 0);
  controls->addWidget(shift_, 0, 1, 1, 3);
  controls->addWidget(shiftLabel_, 0, 4);
  controls->addWidget(new QLabel(tr("Range"), this), 1, 0);
  auto* range = new QHBoxLayout;
  range->addWidget(rangeLo_, 1);
  range->addWidget(new QLabel(QStringLiteral("\u2013"), this));
  range->addWidget(rangeHi_, 1);
  range->addWidget(fit_);
  range->addSpacing(8);
  range->addWidget(log_);
  range->addWidget(sqrt_);
  controls->addLayout(range, 1, 1, 1, 4);
  controls->setColumnStretch(1, 1);

  auto* gradientRow = new QHBoxLayout;
  gradientRow->addWidget(gradientHeader_);
  gradientRow->addStretch(1);
  gradientRow->addWidget(gradientClear_);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 6, 6, 6);
  layout->setSpacing(4);
  layout->addLayout(top);
  layout->addWidget(curve_, 1);
  layout->addWidget(bar_);
  layout->addSpacing(2);
  layout->addLayout(controls);
  layout->addLayout(gradientRow);
  layout->addWidget(gradientSection_, 1);
  setGradientSectionExpanded(false);
}

void TransferFunctionEditor::connectViews() {
  connect(curve_, &OpacityCurveWidget::pointsChanging, this, [this](const OpacityCurveWidget::Points& pts) {
    transfer::TransferFunction tf = tf_;
    tf.opacity = pts;
    preview(tf);
  });
  connect(curve_, &OpacityCurveWidget::pointsEdited, this,
          [this](const OpacityCurveWidget::Points&, const OpacityCurveWidget::Points& after,
                 const QString& what) {
            transfer::TransferFunction tf = tf_;
            tf.opacity = after;
            commit(tf, what);
          });
  connect(bar_, &ColorMapBar::stopsChanging, this, [this](const ColorMapBar::Stops& stops) {
    transfer::TransferFunction tf = tf_;
    tf.color = stops;
    curve_->setFillColors(stops);
    preview(tf);
  });
  connect(bar_, &ColorMapBar::stopsEdited, this,
          [this](const ColorMapBar::Stops&, const ColorMapBar::Stops& after, const QString& what) {
            transfer::TransferFunction tf = tf_;
            tf.color = after;
            commit(tf, what);
          });
  connect(gradient_, &OpacityCurveWidget::pointsChanging, this,
          [this](const OpacityCurveWidget::Points& pts) {
            transfer::TransferFunction tf = tf_;
            tf.gradientOpacity = pts;
            preview(tf);
          });
  connect(gradient_, &OpacityCurveWidget::pointsEdited, this,
          [this](const OpacityCurveWidget::Points&, const OpacityCurveWidget::Points& after,
                 const QString& what) {
            transfer::TransferFunction tf = tf_;
            tf.gradientOpacity = after;
            commit(tf, what);
          });

  connect(curve_, &TfAxisWidget::viewRangeRequested, this, &TransferFunctionEditor::requestViewRange);
  connect(bar_, &TfAxisWidget::viewRangeRequested, this, &TransferFunctionEditor::requestViewRange);
  connect(gradient_, &TfAxisWidget::viewRangeRequested, this, &TransferFunctionEditor::requestGradientRange);
  for (QDoubleSpinBox* box : {rangeLo_, rangeHi_})
    connect(box, &QDoubleSpinBox::editingFinished, this,
            [this] { setViewRange(rangeLo_->value(), rangeHi_->value()); });
  connect(fit_, &QToolButton::clicked, this, &TransferFunctionEditor::fitViewToData);
  connect(log_, &QCheckBox::toggled, this, [this](bool on) {
    curve_->setLogScale(on);
    gradient_->setLogScale(on);
  });
  connect(sqrt_, &QCheckBox::toggled, curve_, &OpacityCurveWidget::setSqrtScale);

  connect(shift_, &QSlider::sliderPressed, this, [this] { shiftBase_ = tf_; });
  connect(shift_, &QSlider::valueChanged, this, &TransferFunctionEditor::shiftMoved);
  connect(shift_, &QSlider::sliderReleased, this, &TransferFunctionEditor::shiftReleased);

  connect(gradientHeader_, &QToolButton::toggled, this, &TransferFunctionEditor::setGradientSectionExpanded);
  connect(gradientClear_, &QToolButton::clicked, this, [this] {
    if (tf_.gradientOpacity.empty()) return;
    transfer::TransferFunction tf = tf_;
    tf.gradientOpacity.clear();
    commit(tf, tr("Turn gradient opacity off"));
  });

  connect(presets_, qOverload<int>(&QComboBox::activated), this, &TransferFunctionEditor::presetActivated);
  connect(save_, &QPushButton::clicked, this, &TransferFunctionEditor::savePresetInteractively);
  connect(&thumbnails_, &PresetThumbnails::thumbnailReady, this, &TransferFunctionEditor::thumbnailReady);
  connect(&histogramJob_, &QFutureWatcher<std::pair<Histogram, Histogram>>::finished, this, [this] {
    if (histogramJob_.isCanceled()) return;
    const auto result = histogramJob_.result();
    setVolumeHistogram(result.first, result.second);
  });
}

void TransferFunctionEditor::setGradientSectionExpanded(bool expanded) {
  gradientSection_->setVisible(expanded);
  gradientClear_->setVisible(expanded);
  if (gradientHeader_->isChecked() != expanded) {
    const QSignalBlocker block(gradientHeader_);
    gradientHeader_->setChecked(expanded);
  }
  gradientHeader_->setArrowType(expanded ? Qt::DownArrow : Qt::RightArrow);
  gradientHeader_->setText(tf_.usesGradientOpacity() ? tr("Gradient opacity (on)")
                                                     : tr("Gradient opacity (off)"));
}

// --- the function --------------------------------------------------------------------------------

void TransferFunctionEditor::showFunction(const transfer::TransferFunction& tf) {
  curve_->setPoints(tf.opacity);
  curve_->setFillColors(tf.color);
  bar_->setStops(tf.color);
  gradient_->setPoints(tf.gradientOpacity);
}

void TransferFunctionEditor::setTransferFunction(const transfer::TransferFunction& tf) {
  tf_ = tf;
  shiftBase_.reset();
  if (shift_->value() != 0) {
    const QSignalBlocker block(shift_);
    shift_->setValue(0);
  }
  shiftLabel_->setText(signedValue(0.0, curve_->unit()));
  showFunction(tf_);
  setGradientSectionExpanded(gradientSection_->isVisible());
  updatePresetSelection();
}

void TransferFunctionEditor::preview(const transfer::TransferFunction& tf) {
  emit previewChanged(tf);
}

void TransferFunctionEditor::commit(const transfer::TransferFunction& after, const QString& what) {
  const transfer::TransferFunction before = tf_;
  tf_ = after;
  showFunction(tf_);
  setGradientSectionExpanded(gradientSection_->isVisible());
  updatePresetSelection();
  emit previewChanged(tf_);
  if (!(before == after)) emit edited(before, after, what);
}

// --- axis ----------------------------------------------------------------------------------------

std::pair<double, double> TransferFunctionEditor::dataRange() const {
  if (histogram_ && !histogram_->empty() && histogram_->maxValue > histogram_->minValue)
    return {histogram_->minValue, histogram_->maxValue};
  return {-1024.0, 3071.0};
}

std::pair<double, double> TransferFunctionEditor::viewRange() const {
  return {curve_->viewLow(), curve_->viewHigh()};
}

void TransferFunctionEditor::setViewRange(double lo, double hi) {
  if (!(std::isfinite(lo) && std::isfinite(hi))) return;
  if (hi < lo) std::swap(lo, hi);
  // Zoom and pan stay near the data and the function: half the data span beyond either end, and
  // no narrower than a few hundred quanta.
  auto [dataLo, dataHi] = dataRange();
  for (const auto& p : tf_.opacity) dataLo = std::min(dataLo, p.x), dataHi = std::max(dataHi, p.x);
  for (const auto& p : tf_.color) dataLo = std::min(dataLo, p.x), dataHi = std::max(dataHi, p.x);
  const double span = dataHi - dataLo, margin = 0.5 * span;
  const double minSpan = span * 2e-3;
  if (hi - lo < minSpan) {
    const double c = 0.5 * (lo + hi);
    lo = c - 0.5 * minSpan;
    hi = c + 0.5 * minSpan;
  }
  if (hi - lo > span + 2 * margin) lo = dataLo - margin, hi = dataHi + margin;
  if (lo < dataLo - margin) hi += (dataLo - margin) - lo, lo = dataLo - margin;
  if (hi > dataHi + margin) lo -= hi - (dataHi + margin), hi = dataHi + margin;
  curve_->setViewRange(lo, hi);
  bar_->setViewRange(lo, hi);
  const int decimals = std::max(0, int(-std::floor(std::log10(curve_->valueQuantum()) + 1e-9)));
  for (QDoubleSpinBox* box : {rangeLo_, rangeHi_}) {
    const QSignalBlocker block(box);
    box->setDecimals(decimals);
    box->setValue(box == rangeLo_ ? lo : hi);
  }
}

void TransferFunctionEditor::requestViewRange(double lo, double hi) {
  setViewRange(lo, hi);
}

void TransferFunctionEditor::requestGradientRange(double lo, double hi) {
  // Gradient magnitudes start at 0; a little room left of it keeps the first point grabbable.
  const double top = std::max(1.0, hi);
  const double bottom = std::max(-0.05 * top, lo);
  if (top - bottom > 1e-6) gradient_->setViewRange(bottom, top);
}

void TransferFunctionEditor::fitViewToData() {
  const auto [lo, hi] = dataRange();
  setViewRange(lo, hi);
}

void TransferFunctionEditor::fitViewToTransferFunction() {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& p : tf_.opacity) lo = std::min(lo, p.x), hi = std::max(hi, p.x);
  for (const auto& p : tf_.color) lo = std::min(lo, p.x), hi = std::max(hi, p.x);
  if (!(hi > lo)) return fitViewToData();
  const double pad = 0.08 * (hi - lo);
  setViewRange(lo - pad, hi + pad);
}

// --- histograms and volume -----------------------------------------------------------------------

void TransferFunctionEditor::setVolumeHistogram(const Histogram& values, const Histogram& gradientMagnitude) {
  const bool rangeChanged =
      !histogram_ || histogram_->minValue != values.minValue || histogram_->maxValue != values.maxValue;
  if (values.empty()) {
    histogram_.reset();
    curve_->clearHistogram();
  } else {
    histogram_ = values;
    curve_->setHistogram(values);
  }
  if (gradientMagnitude.empty()) {
    gradient_->clearHistogram();
  } else {
    gradient_->setHistogram(gradientMagnitude);
    gradient_->setViewRange(0.0, gradientMagnitude.high);
  }
  if (rangeChanged) fitViewToData();
  updateShiftRange();
}

void TransferFunctionEditor::setVolume(std::shared_ptr<const volume::Volume> volume) {
  thumbnails_.setVolume(volume);
  requestThumbnails();
  if (!volume) {
    histogramJob_.setFuture({});
    setVolumeHistogram({}, {});
    return;
  }
  // A new volume replaces the watched job: the old one's result is never applied.
  histogramJob_.setFuture(QtConcurrent::run([volume] {
    return std::make_pair(Histogram::ofValues(*volume), Histogram::ofGradientMagnitude(*volume));
  }));
}

void TransferFunctionEditor::setModality(const QString& modality) {
  if (modality == modality_) return;
  modality_ = modality;
  reloadPresets();
}

void TransferFunctionEditor::setUnit(const QString& unit) {
  curve_->setUnit(unit);
  bar_->setUnit(unit);
  gradient_->setUnit(unit.isEmpty() ? tr("per mm") : unit + QStringLiteral("/mm"));
  for (QDoubleSpinBox* box : {rangeLo_, rangeHi_})
    box->setSuffix(unit.isEmpty() ? QString() : QLatin1Char(' ') + unit);
  shiftLabel_->setText(signedValue(shift_->value() * shiftUnit_, unit));
}

void TransferFunctionEditor::setAppearance(const render::Appearance& appearance) {
  appearance_ = appearance;
}

// --- shift slider --------------------------------------------------------------------------------

void TransferFunctionEditor::updateShiftRange() {
  const auto [lo, hi] = dataRange();
  const double span = hi - lo;
  shiftUnit_ = quantumFor(span);
  const int steps = int(std::min(20000.0, std::round(0.5 * span / shiftUnit_)));
  const QSignalBlocker block(shift_);
  shift_->setRange(-steps, steps);
  shift_->setSingleStep(1);
  shift_->setPageStep(std::max(1, steps / 20));
  shift_->setValue(0);
  shiftLabel_->setText(signedValue(0.0, curve_->unit()));
}

void TransferFunctionEditor::shiftMoved(int value) {
  const double delta = value * shiftUnit_;
  shiftLabel_->setText(signedValue(delta, curve_->unit()));
  if (shift_->isSliderDown()) {
    if (!shiftBase_) shiftBase_ = tf_;
    const transfer::TransferFunction tf = shifted(*shiftBase_, delta);
    showFunction(tf);
    preview(tf);
    return;
  }
  // Keys, the wheel and clicks on the groove: each step is an edit of its own, relative to now.
  if (value == 0) return;
  {
    const QSignalBlocker block(shift_);
    shift_->setValue(0);
  }
  shiftLabel_->setText(signedValue(0.0, curve_->unit()));
  commit(shifted(tf_, delta), tr("Shift transfer function"));
}

void TransferFunctionEditor::shiftReleased() {
  const double delta = shift_->value() * shiftUnit_;
  const transfer::TransferFunction base = shiftBase_.value_or(tf_);
  shiftBase_.reset();
  {
    const QSignalBlocker block(shift_);
    shift_->setValue(0);
  }
  shiftLabel_->setText(signedValue(0.0, curve_->unit()));
  if (delta == 0.0) {
    showFunction(tf_);
    return;
  }
  commit(shifted(base, delta), tr("Shift transfer function"));
}

// --- presets -------------------------------------------------------------------------------------

void TransferFunctionEditor::reloadPresets() {
  library_.reload();
  const QSignalBlocker block(presets_);
  presets_->clear();
  QPixmap blank(kIconSize, kIconSize);
  blank.fill(Qt::transparent);
  presets_->addItem(QIcon(blank), tr("Custom"), -1);
  const auto& all = library_.presets();
  bool separated = false;
  for (int i = 0; i < int(all.size()); ++i) {
    const Preset& p = all[std::size_t(i)];
    if (!modality_.isEmpty() && !p.modality.isEmpty() && p.modality.compare(modality_, Qt::CaseInsensitive) != 0) continue;
    if (!p.builtIn && !separated) {
      presets_->insertSeparator(presets_->count());
      separated = true;
    }
    presets_->addItem(QIcon(blank), p.name, i);
    const int row = presets_->count() - 1;
    presets_->setItemData(row, PresetThumbnails::keyOf(p), kPresetKeyRole);
    QString tip = p.description.isEmpty() ? p.name : p.name + QStringLiteral("\n") + p.description;
    tip += QStringLiteral("\n") +
           (p.builtIn ? tr("Built-in: %1") : tr("Yours: %1")).arg(QDir::toNativeSeparators(p.file));
    presets_->setItemData(row, tip, Qt::ToolTipRole);
  }
  presetWarning_->setVisible(!library_.errors().isEmpty());
  presetWarning_->setToolTip(tr("Presets that could not be read:\n") +
                             library_.errors().join(QLatin1Char('\n')));
  updatePresetSelection();
  requestThumbnails();
}

void TransferFunctionEditor::updatePresetSelection() {
  int row = 0;
  for (int r = 1; r < presets_->count(); ++r) {
    const QVariant index = presets_->itemData(r, kPresetIndexRole);
    if (!index.isValid() || index.toInt() < 0) continue;
    if (library_.presets()[std::size_t(index.toInt())].transfer == tf_) {
      row = r;
      break;
    }
  }
  // "Custom" is shown while no preset matches.
  const QSignalBlocker block(presets_);
  presets_->setCurrentIndex(row);
}

void TransferFunctionEditor::requestThumbnails() {
  for (int r = 1; r < presets_->count(); ++r) {
    const QVariant index = presets_->itemData(r, kPresetIndexRole);
    if (!index.isValid() || index.toInt() < 0) continue;
    const QImage image = thumbnails_.thumbnail(library_.presets()[std::size_t(index.toInt())]);
    if (!image.isNull()) presets_->setItemIcon(r, QIcon(QPixmap::fromImage(image)));
  }
}

void TransferFunctionEditor::thumbnailReady(const QString& key, const QImage& image) {
  for (int r = 1; r < presets_->count(); ++r)
    if (presets_->itemData(r, kPresetKeyRole).toString() == key)
      presets_->setItemIcon(r, QIcon(QPixmap::fromImage(image)));
}

void TransferFunctionEditor::presetActivated(int row) {
  const QVariant index = presets_->itemData(row, kPresetIndexRole);
  if (!index.isValid() || index.toInt() < 0) return updatePresetSelection();
  applyPreset(library_.presets()[std::size_t(index.toInt())]);
}

bool TransferFunctionEditor::applyPreset(const QString& idOrName) {
  const Preset* p = library_.find(idOrName);
  if (!p) return false;
  applyPreset(Preset(*p));
  return true;
}

void TransferFunctionEditor::applyPreset(const Preset& preset) {
  emit presetApplied(preset);
  commit(preset.transfer, tr("Preset \u201c%1\u201d").arg(preset.name));
}

bool TransferFunctionEditor::savePreset(const QString& name, QString* error) {
  Preset p;
  p.name = name.trimmed();
  p.transfer = tf_;
  const int row = presets_->currentIndex();
  const QVariant index = presets_->itemData(row, kPresetIndexRole);
  if (index.isValid() && index.toInt() >= 0)
    p.modality = library_.presets()[std::size_t(index.toInt())].modality;
  if (appearance_) {
    p.shading = appearance_->shading;
    p.blend = appearance_->blend;
  }
  try {
    const Preset saved = library_.save(p);
    reloadPresets();
    for (int r = 1; r < presets_->count(); ++r) {
      const QVariant i = presets_->itemData(r, kPresetIndexRole);
      if (i.isValid() && i.toInt() >= 0 && library_.presets()[std::size_t(i.toInt())].file == saved.file) {
        const QSignalBlocker block(presets_);
        presets_->setCurrentIndex(r);
      }
    }
    return true;
  } catch (const util::Error& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
}

void TransferFunctionEditor::savePresetInteractively() {
  QString suggestion =
      presets_->currentIndex() > 0 ? presets_->currentText() + tr(" (mine)") : tr("My preset");
  bool ok = false;
  const QString name =
      QInputDialog::getText(this, tr("Save preset"), tr("Name:"), QLineEdit::Normal, suggestion, &ok)
          .trimmed();
  if (!ok || name.isEmpty()) return;
  if (library_.userPresetExists(name) &&
      QMessageBox::question(this, tr("Save preset"),
                            tr("A preset of yours named \u201c%1\u201d exists. Replace it?").arg(name)) !=
          QMessageBox::Yes)
    return;
  QString error;
  if (!savePreset(name, &error)) QMessageBox::warning(this, tr("Save preset"), error);
}

}  // namespace tessera::gui
