// SPDX-License-Identifier: MIT
// Session JSON: the scene via core's writer and parser, the UI state beside it.
#include "app/gui/SessionFile.h"

#include <QFile>
#include <QFileInfo>
#include <QSaveFile>

#include "core/util/Error.h"
#include "core/util/Json.h"

namespace tessera::gui {
namespace {

using util::Json;

Json numbers(std::initializer_list<double> v) {
  Json a = Json::array();
  for (double x : v) a.push(x);
  return a;
}

double number(const Json& ui, const char* key, double fallback, const std::string& source) {
  const Json* v = ui.find(key);
  if (!v) return fallback;
  if (!v->isNumber()) throw util::Error(source, std::string("ui.") + key, "expected a number");
  return v->asNumber();
}

std::vector<double> array(const Json& ui, const char* key, std::size_t n, const std::string& source) {
  const Json* v = ui.find(key);
  if (!v) return {};
  if (!v->isArray() || v->asArray().size() != n)
    throw util::Error(source, std::string("ui.") + key, "expected an array of " + std::to_string(n) + " numbers");
  std::vector<double> out;
  for (const Json& x : v->asArray()) {
    if (!x.isNumber()) throw util::Error(source, std::string("ui.") + key, "expected numbers");
    out.push_back(x.asNumber());
  }
  return out;
}

}  // namespace

QByteArray sessionJson(const SessionState& s) {
  Json root = Json::object();
  root.set("tessera", "session");
  root.set("version", 1);
  root.set("scene", io::sceneToJson(s.scene));
  Json ui = Json::object();
  ui.set("layout", s.layout.toStdString());
  ui.set("window", s.window);
  ui.set("level", s.level);
  const auto& c = s.cropBounds;
  ui.set("cropBounds", numbers({c[0], c[1], c[2], c[3], c[4], c[5]}));
  ui.set("cropEnabled", s.cropEnabled);
  ui.set("crosshair", numbers({s.crosshair.x, s.crosshair.y, s.crosshair.z}));
  ui.set("slab", s.slab);
  ui.set("preset", s.preset.toStdString());
  root.set("ui", std::move(ui));
  return QByteArray::fromStdString(root.dump());
}

SessionState parseSession(const QByteArray& text, const QString& sourceName, const QString& baseDir) {
  const std::string source = sourceName.toStdString();
  const Json root = Json::parse(text.toStdString(), source);
  const Json* kind = root.find("tessera");
  if (!root.isObject() || !kind || !kind->isString() || kind->asString() != "session")
    throw util::Error(source, "", "not a Tessera session file");
  const Json* version = root.find("version");
  if (!version || !version->isNumber() || version->asNumber() != 1.0)
    throw util::Error(source, "version", "unsupported session version (this program reads version 1)");
  const Json* scene = root.find("scene");
  if (!scene) throw util::Error(source, "scene", "missing");
  SessionState s;
  s.scene = io::sceneFromJson(*scene, source, baseDir.toStdString());
  const Json empty = Json::object();
  const Json* uiPtr = root.find("ui");
  const Json& ui = uiPtr ? *uiPtr : empty;
  if (const Json* l = ui.find("layout"); l && l->isString()) s.layout = QString::fromStdString(l->asString());
  s.window = number(ui, "window", s.window, source);
  s.level = number(ui, "level", s.level, source);
  const auto crop = array(ui, "cropBounds", 6, source);
  for (std::size_t i = 0; i < crop.size(); ++i) s.cropBounds[i] = crop[i];
  if (const Json* e = ui.find("cropEnabled"); e && e->isBool()) s.cropEnabled = e->asBool();
  const auto cross = array(ui, "crosshair", 3, source);
  if (!cross.empty()) s.crosshair = {cross[0], cross[1], cross[2]};
  s.slab = number(ui, "slab", 0.0, source);
  if (const Json* p = ui.find("preset"); p && p->isString()) s.preset = QString::fromStdString(p->asString());
  return s;
}

void saveSession(const QString& path, const SessionState& state) {
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly))
    throw util::Error(path.toStdString(), "", "cannot write: " + file.errorString().toStdString());
  file.write(sessionJson(state));
  if (!file.commit()) throw util::Error(path.toStdString(), "", "cannot write: " + file.errorString().toStdString());
}

SessionState loadSession(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly))
    throw util::Error(path.toStdString(), "", "cannot read: " + file.errorString().toStdString());
  return parseSession(file.readAll(), path, QFileInfo(path).absolutePath());
}

}  // namespace tessera::gui
