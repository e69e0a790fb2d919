// SPDX-License-Identifier: MIT
#include "TesseraImageDisplay.h"

#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

namespace tessera::plugin {
namespace {

// The quad spans (-1, -1) to quadMax in normalised device coordinates of the viewport.
const char* const kVertexShader = R"(//VTK::System::Dec
in vec4 ndCoordIn;
in vec2 texCoordIn;
out vec2 texCoord;
uniform vec2 quadMax;
uniform float depth;
void main()
{
  gl_Position = vec4(mix(vec2(-1.0), quadMax, 0.5 * ndCoordIn.xy + 0.5), depth, 1.0);
  texCoord = texCoordIn;
}
)";

const char* const kFragmentShader = R"(//VTK::System::Dec
//VTK::Output::Dec
in vec2 texCoord;
uniform sampler2D source;
void main()
{
  gl_FragData[0] = texture2D(source, texCoord);
}
)";

}  // namespace

ImageDisplay::ImageDisplay() : texture_(vtkTextureObject::New()) {}

ImageDisplay::~ImageDisplay() {
  delete quad_;
  texture_->Delete();
}

void ImageDisplay::releaseGraphicsResources(vtkWindow* win) {
  texture_->ReleaseGraphicsResources(win);
  if (quad_) quad_->ReleaseGraphicsResources(win);
  delete quad_;
  quad_ = nullptr;
}

void ImageDisplay::draw(vtkRenderer* ren, int w, int h, const unsigned char* rgba, int rw, int rh, int k,
                        float windowDepth) {
  auto* ctx = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!ctx || rw < 1 || rh < 1) return;
  vtkOpenGLState* state = ctx->GetState();
  texture_->SetContext(ctx);
  const int filter = k == 1 ? vtkTextureObject::Nearest : vtkTextureObject::Linear;
  texture_->SetMinificationFilter(filter);
  texture_->SetMagnificationFilter(filter);
  texture_->SetWrapS(vtkTextureObject::ClampToEdge);
  texture_->SetWrapT(vtkTextureObject::ClampToEdge);
  texture_->Create2DFromRaw(unsigned(rw), unsigned(rh), 4, VTK_UNSIGNED_CHAR, const_cast<unsigned char*>(rgba));

  if (!quad_) quad_ = new vtkOpenGLQuadHelper(ctx, kVertexShader, kFragmentShader, "");
  else ctx->GetShaderCache()->ReadyShaderProgram(quad_->Program);
  if (!quad_->Program) return;

  vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFunc(state);
  vtkOpenGLState::ScopedglDepthMask depthMask(state);
  state->vtkglEnable(GL_BLEND);
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  state->vtkglDepthMask(GL_FALSE);

  texture_->Activate();
  quad_->Program->SetUniformi("source", texture_->GetTextureUnit());
  const float quadMax[2] = {-1.0f + 2.0f * float(rw * k) / float(w), -1.0f + 2.0f * float(rh * k) / float(h)};
  quad_->Program->SetUniform2f("quadMax", quadMax);
  quad_->Program->SetUniformf("depth", 2.0f * windowDepth - 1.0f);
  quad_->Render();
  texture_->Deactivate();
}

}  // namespace tessera::plugin
