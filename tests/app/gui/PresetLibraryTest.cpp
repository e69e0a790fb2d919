// SPDX-License-Identifier: MIT
// Tests of the preset library and the preset thumbnails: every built-in preset parses, is valid and
// classifies the tissues it names at realistic HU values; user presets save atomically and read back
// exactly; broken files are reported by name without stopping the others; names become safe file
// names; thumbnails are rendered by the engine off the GUI thread and cached.
#include <QDir>
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include <set>

#include "app/gui/PresetLibrary.h"
#include "app/gui/PresetThumbnails.h"
#include "core/volume/BrickedVolume.h"
#include "app/gui/TfPhantom.h"
#include "core/util/Error.h"

using namespace tessera;
using gui::Preset;
using gui::PresetLibrary;

namespace {

const QString kBuiltIn = QStringLiteral(TESSERA_SOURCE_DIR "/resources/presets");

void write(const QString& file, const QByteArray& text) {
  QFile f(file);
  QVERIFY(f.open(QIODevice::WriteOnly));
  f.write(text);
}

}  // namespace

class PresetLibraryTest : public QObject {
  Q_OBJECT

 private slots:
  void builtInPresetsParseAndAreValid() {
    QTemporaryDir user;
    PresetLibrary lib(kBuiltIn, user.path());
    QVERIFY2(lib.errors().isEmpty(), qPrintable(lib.errors().join('\n')));
    QVERIFY(lib.presets().size() >= 10);
    std::set<QString> ids;
    for (const Preset& p : lib.presets()) {
      QVERIFY(p.builtIn);
      QVERIFY(!p.name.isEmpty());
      QVERIFY2(p.modality == "CT" || p.modality == "MR", qPrintable(p.file));
      QVERIFY2(!p.description.isEmpty(), qPrintable(p.file));
      QVERIFY2(!p.transfer.opacity.empty(), qPrintable(p.file));
      QVERIFY2(!p.transfer.color.empty(), qPrintable(p.file));
      QVERIFY(p.shading.has_value());
      QVERIFY(p.blend.has_value());
      try {
        p.transfer.validate();
      } catch (const util::Error& e) {
        QFAIL(qPrintable(p.file + ": " + e.what()));
      }
      ids.insert(p.id());
    }
    for (const char* id : {"ct-bone", "ct-skin", "ct-soft-tissue", "ct-muscle", "ct-lung", "ct-angio",
                           "ct-mip", "ct-xray", "mr-default", "mr-angio", "mr-mip"})
      QVERIFY2(ids.count(QString::fromLatin1(id)), id);
  }

  void builtInPresetsShowTheirTissues() {
    QTemporaryDir user;
    const PresetLibrary lib(kBuiltIn, user.path());
    auto opacity = [&](const char* id, double hu) { return lib.find(id)->transfer.evalOpacity(hu); };
    // Air is transparent in every CT preset.
    for (const Preset& p : lib.presets())
      if (p.modality == "CT") QVERIFY2(p.transfer.evalOpacity(-1000.0) == 0.0, qPrintable(p.name));
    QVERIFY(opacity("ct-bone", 40.0) == 0.0 && opacity("ct-bone", 250.0) > 0.0 &&
            opacity("ct-bone", 1000.0) > 0.7);
    QVERIFY(opacity("ct-skin", -1000.0) == 0.0 && opacity("ct-skin", 0.0) > 0.5);
    QVERIFY(opacity("ct-soft-tissue", -100.0) == 0.0 && opacity("ct-soft-tissue", 50.0) > 0.0 &&
            opacity("ct-soft-tissue", 50.0) < 0.1 && opacity("ct-soft-tissue", 1000.0) > 0.5);
    QVERIFY(opacity("ct-muscle", -100.0) == 0.0 && opacity("ct-muscle", 45.0) > 0.2);
    QVERIFY(opacity("ct-lung", -700.0) > 0.0 && opacity("ct-lung", 40.0) == 0.0 &&
            opacity("ct-lung", 1000.0) == 0.0);
    QVERIFY(opacity("ct-angio", 50.0) == 0.0 && opacity("ct-angio", 300.0) > 0.5);
    QCOMPARE(*lib.find("ct-mip")->blend, render::BlendMode::Maximum);  // written as "mip"
    QCOMPARE(*lib.find("mr-mip")->blend, render::BlendMode::Maximum);
    QVERIFY(!lib.find("ct-mip")->shading->enabled);
    QVERIFY(lib.find("ct-soft-tissue")->transfer.usesGradientOpacity());
    QCOMPARE(lib.find("CT Bone")->id(), QStringLiteral("ct-bone"));  // by name, case-insensitive
    QCOMPARE(lib.find("ct bone")->id(), QStringLiteral("ct-bone"));
  }

  void builtInPresetsSurviveSerialisation() {
    QTemporaryDir user;
    const PresetLibrary lib(kBuiltIn, user.path());
    for (const Preset& p : lib.presets()) {
      const Preset back = PresetLibrary::parse(PresetLibrary::serialise(p), p.name);
      QCOMPARE(back.name, p.name);
      QCOMPARE(back.modality, p.modality);
      QCOMPARE(back.description, p.description);
      QCOMPARE(back.transfer, p.transfer);
      QCOMPARE(back.blend, p.blend);
      QCOMPARE(back.shading->specularPower, p.shading->specularPower);
    }
  }

  void defaultFolderIsFound() {
    // Not installed: the source tree's folder (or $TESSERA_PRESET_DIR when set).
    const QString dir = PresetLibrary::defaultBuiltInDir();
    QVERIFY(!dir.isEmpty());
    QVERIFY(QFileInfo::exists(dir + "/ct-bone.json"));
  }

  void userPresetRoundTrip() {
    QTemporaryDir user;
    PresetLibrary lib(kBuiltIn, user.path() + "/presets");  // created on the first save
    const std::size_t builtIns = lib.presets().size();
    Preset p;
    p.name = "My Bone / test: v2";
    p.modality = "CT";
    p.transfer.opacity = {{-1000, 0}, {212.5, 0.125}, {900, 0.9}};
    p.transfer.color = {{200, {0.1, 0.2, 0.3}}, {900, {1, 0.95, 0.9}}};
    p.transfer.gradientOpacity = {{0, 0.25}, {75.5, 1}};
    p.shading = render::Shading{true, 0.12, 0.66, 0.33, 42};
    p.blend = render::BlendMode::Maximum;
    QVERIFY(!lib.userPresetExists(p.name));
    const Preset saved = lib.save(p);
    QCOMPARE(QFileInfo(saved.file).fileName(), QStringLiteral("my-bone-test-v2.json"));
    QVERIFY(lib.userPresetExists(p.name));
    QCOMPARE(QDir(user.path() + "/presets").entryList(QDir::Files),
             QStringList{"my-bone-test-v2.json"});  // no temp file left

    PresetLibrary again(kBuiltIn, user.path() + "/presets");
    QCOMPARE(again.presets().size(), builtIns + 1);
    const Preset& back = again.presets().back();  // user presets after the built-in ones
    QVERIFY(!back.builtIn);
    QCOMPARE(back.name, p.name);
    QCOMPARE(back.transfer, p.transfer);
    QCOMPARE(back.shading->ambient, 0.12);
    QCOMPARE(back.shading->specularPower, 42.0);
    QVERIFY(back.shading->enabled);
    QCOMPARE(*back.blend, render::BlendMode::Maximum);
    QCOMPARE(again.find("my-bone-test-v2"), &back);

    // Saving again under the same name replaces the file.
    p.transfer.opacity[1].alpha = 0.5;
    lib.save(p);
    QCOMPARE(QDir(user.path() + "/presets").entryList(QDir::Files).size(), 1);
    again.reload();
    QCOMPARE(again.presets().back().transfer.opacity[1].alpha, 0.5);
    // A user preset named like a built-in one wins in find(), both stay listed.
    Preset mine = *again.find("ct-bone");
    mine.transfer.opacity.back().alpha = 0.5;
    again.save(mine);
    QVERIFY(!again.find("CT Bone")->builtIn);
    QCOMPARE(again.presets().size(), builtIns + 2);
    QVERIFY(again.remove(*again.find("CT Bone")));
    QVERIFY(again.find("CT Bone")->builtIn);
    QVERIFY(!again.remove(*again.find("CT Bone")));  // built-in presets are never removed
  }

  void brokenFilesAreReportedByName() {
    QTemporaryDir user;
    write(user.filePath("syntax.json"), "{\"name\": \"A\", \"transfer\": {\"opacity\": [[0, 0],]}}");
    write(user.filePath("alpha.json"),
          "{\"name\": \"B\", \"transfer\": {\"opacity\": [[0, 0], [100, 1.5]]}}");
    write(user.filePath("unsorted.json"),
          "{\"name\": \"C\", \"transfer\": {\"color\": [[100, 1, 1, 1], [0, 0, 0, 0]]}}");
    write(user.filePath("key.json"), "{\"name\": \"D\", \"transfer\": {}, \"camera\": {}}");
    write(user.filePath("shading.json"),
          "{\"name\": \"E\", \"transfer\": {}, \"shading\": {\"specularPower\": 3}}");
    write(user.filePath("noname.json"), "{\"transfer\": {}}");
    write(user.filePath("array.json"), "[]");
    write(user.filePath("good.json"),
          "{\"name\": \"Good\", \"transfer\": {\"opacity\": [[0, 0], [100, 1]]}}");
    PresetLibrary lib(kBuiltIn, user.path());
    const QStringList errors = lib.errors();
    QCOMPARE(errors.size(), 7);
    auto reported = [&](const char* file, const char* where) {
      for (const QString& e : errors)
        if (e.contains(QDir::toNativeSeparators(user.filePath(file))) && e.contains(QLatin1String(where)))
          return true;
      qWarning() << errors;
      return false;
    };
    QVERIFY(reported("syntax.json", "1:"));  // line:column of the syntax error
    QVERIFY(reported("alpha.json", "transfer.opacity[1]"));
    QVERIFY(reported("unsorted.json", "transfer.color[1]"));
    QVERIFY(reported("key.json", "camera"));
    QVERIFY(reported("shading.json", "shading.specularPower"));
    QVERIFY(reported("noname.json", "name"));
    QVERIFY(reported("array.json", "object"));
    QVERIFY(lib.find("Good"));
    QVERIFY(lib.find("ct-bone"));
  }

  void namesBecomeSafeFileNames() {
    QCOMPARE(PresetLibrary::fileNameFor("CT Bone"), QStringLiteral("ct-bone"));
    QCOMPARE(PresetLibrary::fileNameFor("  ../../etc/passwd  "), QStringLiteral("etc-passwd"));
    QCOMPARE(PresetLibrary::fileNameFor("Knochen (weiß) #2"), QStringLiteral("knochen-weiß-2"));
    QCOMPARE(PresetLibrary::fileNameFor("***"), QStringLiteral("preset"));
    QCOMPARE(PresetLibrary::fileNameFor(QString(200, 'a')).size(), 64);
  }

  // --- thumbnails --------------------------------------------------------------------------------

  void thumbnailsRenderOffThreadAndCache() {
    QTemporaryDir user;
    const PresetLibrary lib(kBuiltIn, user.path());
    gui::PresetThumbnails thumbs;
    QSignalSpy ready(&thumbs, &gui::PresetThumbnails::thumbnailReady);
    const Preset& bone = *lib.find("ct-bone");
    QVERIFY(thumbs.thumbnail(bone).isNull());  // queued
    QVERIFY(ready.wait(20000));
    QCOMPARE(ready[0][0].toString(), gui::PresetThumbnails::keyOf(bone));
    const QImage image = ready[0][1].value<QImage>();
    QCOMPARE(image.size(), QSize(96, 96));
    // The phantom's bones show: a good part of the image is brighter than the background.
    int bright = 0;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x) bright += qGray(image.pixel(x, y)) > 80;
    QVERIFY2(bright > 96 * 96 / 50, qPrintable(QString::number(bright)));
    QCOMPARE(thumbs.thumbnail(bone), image);  // cached now
    const QString dir = qEnvironmentVariable("TESSERA_TEST_IMAGES", QDir::tempPath());
    QDir().mkpath(dir);
    image.save(dir + "/tf-thumbnail-ct-bone-phantom.png");

    // Another volume: new thumbnails; the old volume's come back from the cache.
    auto other = std::make_shared<volume::Volume>(*gui::tfPhantom());
    thumbs.setVolume(other);
    QVERIFY(thumbs.thumbnail(bone).isNull());
    QVERIFY(ready.wait(20000));
    thumbs.setVolume(nullptr);
    QCOMPARE(thumbs.thumbnail(bone), image);
  }

  // Every preset's thumbnail of one volume renders from one bricking of its downsampled copy.
  void thumbnailsOfAVolumeBrickItOnce() {
    QTemporaryDir user;
    const PresetLibrary lib(kBuiltIn, user.path());
    QVERIFY(lib.presets().size() >= 5);
    gui::PresetThumbnails thumbs;
    thumbs.setVolume(std::make_shared<volume::Volume>(*gui::tfPhantom()));
    const std::uint64_t before = volume::BrickedVolume::buildCount();
    for (const Preset& p : lib.presets()) thumbs.thumbnail(p);
    thumbs.waitForDone();
    QCoreApplication::processEvents();
    for (const Preset& p : lib.presets()) QVERIFY2(!thumbs.thumbnail(p).isNull(), qPrintable(p.name));
    QCOMPARE(volume::BrickedVolume::buildCount() - before, std::uint64_t(1));
  }

  void downsampleKeepsTheWorldBox() {
    volume::Geometry g;
    g.dims = {300, 300, 40};
    g.spacing = {0.5, 0.5, 4.0};
    g.origin = {-75, -75, 10};
    auto v = std::make_shared<volume::Volume>(volume::VoxelType::Int16, g);
    for (int k = 0; k < g.dims.z; ++k)
      for (int j = 0; j < g.dims.y; ++j)
        for (int i = 0; i < g.dims.x; ++i) v->setValue(i, j, k, 100.0);
    v->updateRange();
    const auto small = gui::PresetThumbnails::downsample(v, 80);
    QVERIFY(small->dims().x <= 81 && small->dims().z == 40);  // 4 mm slices are kept
    QCOMPARE(small->geometry().spacing.x, 2.0);
    QCOMPARE(small->minValue(), 100.0);
    QCOMPARE(small->maxValue(), 100.0);
    // The first output voxel is the centre of the first 4 x 4 x 1 block.
    QCOMPARE(small->geometry().origin.x, -75.0 + 0.75);
    QCOMPARE(small->geometry().origin.z, 10.0);
    // A small volume is used as it is.
    QCOMPARE(gui::PresetThumbnails::downsample(gui::tfPhantom()), gui::tfPhantom());
  }
};

QTEST_MAIN(PresetLibraryTest)
#include "PresetLibraryTest.moc"
