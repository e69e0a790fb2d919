// SPDX-License-Identifier: MIT
#pragma once
// The slice views' mouse: a left click (press and release within 3 pixels) moves the crosshair, a
// left drag changes window / level, the wheel scrolls slices, right drag zooms and middle drag pans
// (vtkInteractorStyleImage's own). Mouse motion without a button reports the value under the cursor.
#include "vtkInteractorStyleImage.h"

namespace tessera::gui {

class SliceView;

class SliceInteractorStyle : public vtkInteractorStyleImage {
 public:
  static SliceInteractorStyle* New();
  vtkTypeMacro(SliceInteractorStyle, vtkInteractorStyleImage);
  void setView(SliceView* view) { view_ = view; }

  void OnLeftButtonDown() override;
  void OnLeftButtonUp() override;
  void OnMouseMove() override;
  void OnMouseWheelForward() override;
  void OnMouseWheelBackward() override;
  void OnChar() override {}  // no VTK key bindings (r, w, s, 3, ...): the application has its own
  void OnKeyPress() override;  // Up / Down: next / previous slice

 private:
  SliceView* view_ = nullptr;
  bool leftDown_ = false, dragging_ = false;
  int pressX_ = 0, pressY_ = 0, lastX_ = 0, lastY_ = 0;
};

}  // namespace tessera::gui
