#include "ui/render/OffscreenRender.h"

#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "core/common/Error.h"
#include "ui/render/XDisplay.h"

namespace lidarscope::ui {

namespace {
double median(std::vector<double> times) {
  std::nth_element(times.begin(), times.begin() + static_cast<std::ptrdiff_t>(times.size() / 2),
                   times.end());
  return times[times.size() / 2];
}
// An offscreen window of width x height showing `scene` (no multisampling, so that images
// repeat exactly), its level of detail selected for that size.
vtkSmartPointer<vtkRenderWindow> offscreenWindow(CloudScene& scene, int width, int height) {
  requireXDisplay();
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(width, height);
  scene.addTo(window);
  scene.updateDetail(width, height);
  return window;
}
}  // namespace

OrbitTiming orbitTiming(CloudScene& scene, int width, int height, int frames) {
  if (frames < 1) {
    throw core::ParameterError("frames must be at least 1");
  }
  const vtkSmartPointer<vtkRenderWindow> window = offscreenWindow(scene, width, height);
  window->Render();  // first frame: buffers uploaded to the GL
  const auto secondsOf = [](auto start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  std::vector<double> frameTimes;
  for (int f = 0; f < frames; ++f) {
    scene.renderer()->GetActiveCamera()->Azimuth(5.0);
    const auto start = std::chrono::steady_clock::now();
    window->Render();
    window->WaitForCompletion();
    frameTimes.push_back(secondsOf(start));
  }
  OrbitTiming timing;
  timing.frameSeconds = median(frameTimes);
  // At rest after each step: the view's selection, its upload and the frame that shows it.
  std::vector<double> refineTimes;
  for (int f = 0; f < frames; ++f) {
    scene.renderer()->GetActiveCamera()->Azimuth(5.0);
    const auto start = std::chrono::steady_clock::now();
    if (!scene.updateDetail(width, height)) {
      break;  // nothing to refine: every point, or every n-th, is drawn
    }
    window->Render();
    window->WaitForCompletion();
    refineTimes.push_back(secondsOf(start));
  }
  timing.refineSeconds = refineTimes.empty() ? 0.0 : median(refineTimes);
  scene.removeFrom(window);
  return timing;
}

namespace {
RgbImage capture(vtkRenderWindow* window) {
  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  capture->SetInputBufferTypeToRGB();
  capture->ReadFrontBufferOff();
  capture->Update();
  vtkImageData* image = capture->GetOutput();
  RgbImage out;
  int dims[3];
  image->GetDimensions(dims);
  out.width = dims[0];
  out.height = dims[1];
  auto* scalars = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  out.rgb.assign(scalars->GetPointer(0), scalars->GetPointer(0) + 3 * out.width * out.height);
  return out;
}

// Two frames, over black and over white: a pixel's opacity is what the background did not change
// (1 - (white - black)), its colour the black frame's over that opacity. Exact for the opaque
// points and for every blended edge, where keying out the background colour would leave fringes.
RgbImage matte(const RgbImage& overBlack, const RgbImage& overWhite) {
  RgbImage out = overBlack;
  const std::size_t pixels = out.rgb.size() / 3;
  out.alpha.resize(pixels);
  for (std::size_t i = 0; i < pixels; ++i) {
    int change = 0;
    for (std::size_t c = 0; c < 3; ++c) {
      change = std::max(change, overWhite.rgb[3 * i + c] - overBlack.rgb[3 * i + c]);
    }
    const int alpha = std::clamp(255 - change, 0, 255);
    out.alpha[i] = static_cast<std::uint8_t>(alpha);
    for (std::size_t c = 0; c < 3; ++c) {
      out.rgb[3 * i + c] = static_cast<std::uint8_t>(
          alpha == 0 ? 0 : std::min(255, overBlack.rgb[3 * i + c] * 255 / alpha));
    }
  }
  return out;
}
}  // namespace

RgbImage renderOffscreen(CloudScene& scene, int width, int height, bool transparent) {
  if (width < 16 || height < 16 || width > 16384 || height > 16384) {
    throw core::ParameterError("image size must be 16..16384 pixels per side, got " +
                               std::to_string(width) + "x" + std::to_string(height));
  }
  const vtkSmartPointer<vtkRenderWindow> window = offscreenWindow(scene, width, height);
  RgbImage out;
  if (transparent) {
    double background[3];
    scene.renderer()->GetBackground(background);
    scene.renderer()->SetBackground(0.0, 0.0, 0.0);
    window->Render();
    const RgbImage overBlack = capture(window);
    scene.renderer()->SetBackground(1.0, 1.0, 1.0);
    window->Render();
    out = matte(overBlack, capture(window));
    scene.renderer()->SetBackground(background);
  } else {
    window->Render();
    out = capture(window);
  }
  scene.removeFrom(window);
  return out;
}

void writePng(const RgbImage& image, const std::string& path) {
  vtkNew<vtkImageData> data;
  data->SetDimensions(image.width, image.height, 1);
  const bool withAlpha = !image.alpha.empty();
  data->AllocateScalars(VTK_UNSIGNED_CHAR, withAlpha ? 4 : 3);
  auto* pixels = static_cast<std::uint8_t*>(data->GetScalarPointer());
  if (withAlpha) {
    for (std::size_t i = 0; i < image.alpha.size(); ++i) {
      std::copy_n(image.rgb.begin() + static_cast<std::ptrdiff_t>(3 * i), 3, pixels + 4 * i);
      pixels[4 * i + 3] = image.alpha[i];
    }
  } else {
    std::copy(image.rgb.begin(), image.rgb.end(), pixels);
  }
  const std::string temporary = path + ".partial";
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(temporary.c_str());
  writer->SetInputData(data);
  writer->Write();
  std::error_code error;
  if (writer->GetErrorCode() != 0 || !std::filesystem::exists(temporary, error)) {
    std::filesystem::remove(temporary, error);
    throw core::IoError(path, "", "cannot write the PNG");
  }
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::filesystem::remove(temporary, error);
    throw core::IoError(path, "", "cannot move the PNG into place");
  }
}

RgbImage readPng(const std::string& path) {
  vtkNew<vtkPNGReader> reader;
  if (!std::filesystem::exists(path) || reader->CanReadFile(path.c_str()) == 0) {
    throw core::IoError(path, "", "not a readable PNG");
  }
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  const int components = image->GetNumberOfScalarComponents();
  RgbImage out;
  out.width = dims[0];
  out.height = dims[1];
  out.rgb.resize(static_cast<std::size_t>(3 * out.width * out.height));
  const auto* source = static_cast<const std::uint8_t*>(image->GetScalarPointer());
  // Grey + alpha (2) and RGBA (4) keep their last channel as alpha.
  const bool withAlpha = components == 2 || components == 4;
  const int colorChannels = withAlpha ? components - 1 : components;
  if (withAlpha) {
    out.alpha.resize(static_cast<std::size_t>(out.width * out.height));
  }
  for (int i = 0; i < out.width * out.height; ++i) {
    for (int c = 0; c < 3; ++c) {
      out.rgb[static_cast<std::size_t>(3 * i + c)] =
          source[i * components + std::min(c, colorChannels - 1)];
    }
    if (withAlpha) {
      out.alpha[static_cast<std::size_t>(i)] = source[i * components + components - 1];
    }
  }
  return out;
}

}  // namespace lidarscope::ui
