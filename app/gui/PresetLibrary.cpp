// SPDX-License-Identifier: MIT
#include "app/gui/PresetLibrary.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <QStandardPaths>

#include <algorithm>

#include "core/io/Scene.h"
#include "core/util/Error.h"
#include "core/util/Json.h"

namespace tessera::gui {
namespace {

using util::Json;

constexpr std::string_view kKeys[] = {"name", "modality", "description", "transfer", "shading", "blend"};

// Preset files are small; anything this big is not one.
constexpr qint64 kMaxPresetBytes = 1 << 20;

std::string describe(const Json& v) {
  return std::string(Json::describe(v.type()));
}

QString optionalString(const Json& root, std::string_view key, const std::string& source) {
  const Json* v = root.find(key);
  if (!v) return {};
  if (!v->isString()) throw util::Error(source, std::string(key), "expected a string, found " + describe(*v));
  return QString::fromStdString(v->asString());
}

// The source tree's presets, for a build that was not installed: from the compile definition when the
// build gives one, else from this file's own path (CMake compiles it by absolute path).
QString sourceTreePresets() {
#ifdef TESSERA_SOURCE_DIR
  return QDir(QStringLiteral(TESSERA_SOURCE_DIR)).filePath(QStringLiteral("resources/presets"));
#else
  QDir dir = QFileInfo(QStringLiteral(__FILE__)).absoluteDir();  // <source>/app/gui
  return dir.cdUp() && dir.cdUp() ? dir.filePath(QStringLiteral("resources/presets")) : QString();
#endif
}

}  // namespace

QString Preset::id() const {
  return file.isEmpty() ? PresetLibrary::fileNameFor(name) : QFileInfo(file).completeBaseName();
}

PresetLibrary::PresetLibrary(const QString& builtInDir, const QString& userDir) {
  setDirectories(builtInDir, userDir);
}

QString PresetLibrary::defaultBuiltInDir() {
  QStringList candidates;
  const QString env = qEnvironmentVariable("TESSERA_PRESET_DIR");
  if (!env.isEmpty()) return env;
  if (QCoreApplication::instance())
    candidates
        << QDir(QCoreApplication::applicationDirPath()).filePath(QStringLiteral("../share/tessera/presets"));
  candidates << QStandardPaths::locate(QStandardPaths::GenericDataLocation, QStringLiteral("tessera/presets"),
                                       QStandardPaths::LocateDirectory);
  candidates << sourceTreePresets();
  for (const QString& c : candidates)
    if (!c.isEmpty() && QFileInfo(c).isDir()) return QDir::cleanPath(c);
  return {};
}

QString PresetLibrary::defaultUserDir() {
  return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
      .filePath(QStringLiteral("presets"));
}

void PresetLibrary::setDirectories(const QString& builtInDir, const QString& userDir) {
  builtInDir_ = builtInDir.isEmpty() ? defaultBuiltInDir() : builtInDir;
  userDir_ = userDir.isEmpty() ? defaultUserDir() : userDir;
  reload();
}

void PresetLibrary::reload() {
  presets_.clear();
  errors_.clear();
  if (!builtInDir_.isEmpty()) scan(builtInDir_, true);
  if (!userDir_.isEmpty()) scan(userDir_, false);
}

void PresetLibrary::scan(const QString& dir, bool builtIn) {
  const QDir d(dir);
  if (!d.exists()) {
    if (builtIn)
      errors_ << QObject::tr("%1: built-in preset folder not found").arg(QDir::toNativeSeparators(dir));
    return;
  }
  std::vector<Preset> found;
  for (const QFileInfo& f :
       d.entryInfoList({QStringLiteral("*.json")}, QDir::Files | QDir::Readable, QDir::Name)) {
    try {
      Preset p = load(f.absoluteFilePath());
      p.builtIn = builtIn;
      found.push_back(std::move(p));
    } catch (const util::Error& e) {
      errors_ << QString::fromStdString(e.what());
    }
  }
  if (!builtIn)
    std::stable_sort(found.begin(), found.end(), [](const Preset& a, const Preset& b) {
      return a.name.compare(b.name, Qt::CaseInsensitive) < 0;
    });
  for (Preset& p : found) presets_.push_back(std::move(p));
}

const Preset* PresetLibrary::find(const QString& idOrName) const {
  const Preset* best = nullptr;
  for (const Preset& p : presets_) {
    if (p.id().compare(idOrName, Qt::CaseInsensitive) != 0 &&
        p.name.compare(idOrName, Qt::CaseInsensitive) != 0)
      continue;
    if (!best || (best->builtIn && !p.builtIn)) best = &p;
  }
  return best;
}

bool PresetLibrary::userPresetExists(const QString& name) const {
  return QFileInfo::exists(QDir(userDir_).filePath(fileNameFor(name) + QStringLiteral(".json")));
}

Preset PresetLibrary::save(const Preset& preset) {
  const QString file = QDir(userDir_).filePath(fileNameFor(preset.name) + QStringLiteral(".json"));
  const std::string source = QDir::toNativeSeparators(file).toStdString();
  const QByteArray text = serialise(preset);  // throws for a preset that would not read back
  if (!QDir().mkpath(userDir_))
    throw util::Error(source, "",
                      "cannot create the folder " + QDir::toNativeSeparators(userDir_).toStdString());
  QSaveFile out(file);
  if (!out.open(QIODevice::WriteOnly) || out.write(text) != text.size() || !out.commit())
    throw util::Error(source, "", "cannot write: " + out.errorString().toStdString());
  reload();
  for (const Preset& p : presets_)
    if (!p.builtIn && QFileInfo(p.file) == QFileInfo(file)) return p;
  throw util::Error(source, "", "the saved preset does not read back");
}

bool PresetLibrary::remove(const Preset& preset) {
  if (preset.builtIn || preset.file.isEmpty() || QFileInfo(preset.file).absoluteDir() != QDir(userDir_))
    return false;
  const bool removed = QFile::remove(preset.file);
  reload();
  return removed;
}

QString PresetLibrary::fileNameFor(const QString& name) {
  QString out;
  bool dash = false;
  for (const QChar c : name) {
    if (c.isLetterOrNumber()) {
      if (dash && !out.isEmpty()) out += QLatin1Char('-');
      out += c.toLower();
      dash = false;
    } else {
      dash = true;
    }
  }
  out.truncate(64);
  while (out.endsWith(QLatin1Char('-'))) out.chop(1);
  return out.isEmpty() ? QStringLiteral("preset") : out;
}

Preset PresetLibrary::load(const QString& file) {
  const std::string source = QDir::toNativeSeparators(file).toStdString();
  QFile in(file);
  if (!in.open(QIODevice::ReadOnly))
    throw util::Error(source, "", "cannot read: " + in.errorString().toStdString());
  if (in.size() > kMaxPresetBytes)
    throw util::Error(source, "", "too large for a preset (" + std::to_string(in.size()) + " bytes)");
  Preset p = parse(in.readAll(), QDir::toNativeSeparators(file));
  p.file = QFileInfo(file).absoluteFilePath();
  return p;
}

Preset PresetLibrary::parse(const QByteArray& text, const QString& sourceName) {
  const std::string source = sourceName.toStdString();
  const Json root = Json::parse(std::string_view(text.constData(), std::size_t(text.size())), source);
  if (!root.isObject())
    throw util::Error(source, "", "expected an object at the top level, found " + describe(root));
  for (const auto& [key, value] : root.asObject())
    if (std::find(std::begin(kKeys), std::end(kKeys), key) == std::end(kKeys))
      throw util::Error(
          source, key,
          "unknown key (a preset holds name, modality, description, transfer, shading and blend)");
  Preset p;
  p.name = optionalString(root, "name", source).trimmed();
  if (p.name.isEmpty())
    throw util::Error(source, "name", "missing: every preset needs a name to show in the list");
  p.modality = optionalString(root, "modality", source);
  p.description = optionalString(root, "description", source);
  const Json* transfer = root.find("transfer");
  if (!transfer) throw util::Error(source, "transfer", "missing: a preset is a transfer function");

  // The scene file's section readers: the same checks, messages and JSON paths as in a scene file.
  p.transfer = io::transferFromJson(*transfer, source);
  if (const Json* shading = root.find("shading")) p.shading = io::shadingFromJson(*shading, source);
  if (const Json* blend = root.find("blend"))
    p.blend = io::blendFromJson(blend->isString() && blend->asString() == "mip" ? Json("maximum") : *blend, source);
  return p;
}

QByteArray PresetLibrary::serialise(const Preset& preset) {
  preset.transfer.validate();
  Json out = Json::object();
  out.set("name", preset.name.trimmed().toStdString());
  if (!preset.modality.isEmpty()) out.set("modality", preset.modality.toStdString());
  if (!preset.description.isEmpty()) out.set("description", preset.description.toStdString());
  out.set("transfer", io::transferToJson(preset.transfer));
  if (preset.shading) out.set("shading", io::shadingToJson(*preset.shading));
  if (preset.blend) out.set("blend", io::blendToJson(*preset.blend));
  const std::string text = out.dump() + "\n";
  // What is written must read back as the same preset.
  parse(QByteArray::fromStdString(text), QStringLiteral("<preset %1>").arg(preset.name));
  return QByteArray::fromStdString(text);
}

}  // namespace tessera::gui
