// SPDX-License-Identifier: MIT
#pragma once
// tessera::plugin::ImageDisplay - draws the engine's premultiplied RGBA image into the renderer's
// viewport with one textured quad (blend ONE, ONE_MINUS_SRC_ALPHA; depth test on, depth writes off).
//
// Why not vtkRayCastImageDisplayHelper: it puts texel centres on the quad's corners, which stretches
// an n-pixel image by (n-1)/n - half a pixel at the viewport's border, measured as a 33 dB PSNR loss
// against the reference on the CT head. Here texel i covers exactly the pixels of its ray: a full-
// resolution image is drawn pixel for pixel (nearest filtering), a subsampled one (k > 1, rays through
// ((i + 0.5) k, (j + 0.5) k)) spans rw*k x rh*k pixels with bilinear filtering and is clipped by the
// viewport.
class vtkOpenGLQuadHelper;
class vtkRenderer;
class vtkTextureObject;
class vtkWindow;

namespace tessera::plugin {

class ImageDisplay {
 public:
  ImageDisplay();
  ~ImageDisplay();
  ImageDisplay(const ImageDisplay&) = delete;
  ImageDisplay& operator=(const ImageDisplay&) = delete;

  // rgba: rw x rh premultiplied 8-bit RGBA, rows from the bottom. k: the subsampling factor.
  // windowDepth in [0, 1]: the depth the quad is tested at.
  void draw(vtkRenderer* ren, int viewportWidth, int viewportHeight, const unsigned char* rgba, int rw, int rh,
            int k, float windowDepth);
  void releaseGraphicsResources(vtkWindow* win);

 private:
  vtkTextureObject* texture_;
  vtkOpenGLQuadHelper* quad_ = nullptr;
};

}  // namespace tessera::plugin
