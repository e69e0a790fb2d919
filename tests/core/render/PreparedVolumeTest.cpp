// SPDX-License-Identifier: MIT
// A volume bricked ahead of time renders exactly as one the engine bricks itself; a prepared volume of
// another brick size is rebricked; holds() recognises the same voxels only; cancelling keeps nothing.
#include <gtest/gtest.h>

#include <thread>

#include "core/render/PreparedVolume.h"
#include "core/render/Raycaster.h"
#include "core/util/Error.h"
#include "tests/reference/ImageMetrics.h"
#include "tests/support/TestScenes.h"

namespace tessera::render {
namespace {

TEST(PreparedVolume, RendersExactlyAsEngineBricking) {
  auto head = testing::ctHead();
  // Built on another thread, as an application's loader does.
  std::shared_ptr<const PreparedVolume> prepared;
  std::thread([&] { prepared = prepareVolume(head, 16, 2); }).join();
  ASSERT_TRUE(prepared);
  EXPECT_TRUE(prepared->holds(*head));
  EXPECT_GT(prepared->brickingMs, 0.0);

  EngineOptions o;
  o.brickSize = 16;
  o.threads = 2;
  Raycaster own(o), adopted(o);
  own.setVolume(head);
  adopted.setVolume(prepared);
  const View view = testing::orbitView(head->geometry(), 30.0, 15.0, false, 96);
  const Appearance a = testing::appearance(true, 0.7);
  for (Raycaster* r : {&own, &adopted}) r->setTransferFunction(testing::boneTF());
  EXPECT_TRUE(reference::identical(own.render(a, view), adopted.render(a, view)));
  EXPECT_EQ(adopted.memory().brickBytes, own.memory().brickBytes);

  // Another brick size: the engine bricks the volume itself at its own size.
  o.brickSize = 32;
  Raycaster other(o);
  other.setVolume(prepared);
  other.setTransferFunction(testing::boneTF());
  own.setOptions(o);
  EXPECT_TRUE(reference::identical(own.render(a, view), other.render(a, view)));
}

TEST(PreparedVolume, HoldsOnlyTheSameVoxels) {
  auto head = testing::ctHead();
  auto prepared = prepareVolume(head, 32, 1);
  volume::Volume copy = *head;  // equal values, other memory
  EXPECT_FALSE(prepared->holds(copy));
  auto moved = volume::Volume::wrap(head->type(), head->geometry(), std::const_pointer_cast<volume::Volume>(head), const_cast<std::byte*>(head->bytes()));
  EXPECT_TRUE(prepared->holds(moved)) << "a view of the same memory and geometry";
  volume::Geometry shifted = head->geometry();
  shifted.origin.x += 1e-9;
  EXPECT_FALSE(prepared->holds(volume::Volume::wrap(head->type(), shifted, std::const_pointer_cast<volume::Volume>(head), const_cast<std::byte*>(head->bytes()))));
}

TEST(PreparedVolume, CancelAndBadInputThrow) {
  auto head = testing::ctHead();
  int calls = 0;
  try {
    prepareVolume(head, 32, 1, [&](double) { return ++calls < 2; });
    ADD_FAILURE() << "a cancelled preparation returned";
  } catch (const util::Error& e) {
    EXPECT_NE(std::string(e.what()).find("cancelled"), std::string::npos) << e.what();
  }
  EXPECT_THROW(prepareVolume(nullptr, 32), util::Error);
  EXPECT_THROW(prepareVolume(head, 24), util::Error);
  Raycaster r;
  EXPECT_THROW(r.setVolume(std::shared_ptr<const PreparedVolume>()), util::Error);
}

}  // namespace
}  // namespace tessera::render
