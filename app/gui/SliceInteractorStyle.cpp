// SPDX-License-Identifier: MIT
// SliceInteractorStyle: click vs drag on the left button, wheel to slices, hover values.
#include "app/gui/SliceInteractorStyle.h"

#include <string>

#include <cstdlib>

#include "app/gui/SliceView.h"
#include "vtkObjectFactory.h"
#include "vtkRenderWindowInteractor.h"

namespace tessera::gui {

vtkStandardNewMacro(SliceInteractorStyle);

void SliceInteractorStyle::OnLeftButtonDown() {
  const int* p = GetInteractor()->GetEventPosition();
  leftDown_ = true;
  dragging_ = false;
  if (view_) view_->forgetClick();
  pressX_ = lastX_ = p[0];
  pressY_ = lastY_ = p[1];
}

void SliceInteractorStyle::OnLeftButtonUp() {
  if (leftDown_ && !dragging_ && view_) view_->clickAt(pressX_, pressY_);
  leftDown_ = dragging_ = false;
}

void SliceInteractorStyle::OnMouseMove() {
  const int* p = GetInteractor()->GetEventPosition();
  if (leftDown_ && view_) {
    if (!dragging_ && std::abs(p[0] - pressX_) + std::abs(p[1] - pressY_) > 3) {
      dragging_ = true;
      view_->beginWindowLevel();
    }
    if (dragging_) view_->windowLevelDrag(p[0] - pressX_, p[1] - pressY_);
    lastX_ = p[0];
    lastY_ = p[1];
    return;
  }
  if (view_) view_->hoverAt(p[0], p[1]);
  vtkInteractorStyleImage::OnMouseMove();  // zoom and pan while their buttons are held
}

void SliceInteractorStyle::OnKeyPress() {
  const std::string key = this->Interactor ? this->Interactor->GetKeySym() : "";
  if (view_ && key == "Up") view_->scroll(1);
  else if (view_ && key == "Down") view_->scroll(-1);
  else vtkInteractorStyleImage::OnKeyPress();
}

void SliceInteractorStyle::OnMouseWheelForward() {
  if (view_) view_->scroll(1);
}

void SliceInteractorStyle::OnMouseWheelBackward() {
  if (view_) view_->scroll(-1);
}

}  // namespace tessera::gui
