#include "steady/sim/video.hpp"

#include <GL/osmesa.h>
#include <dlfcn.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace steady::sim {
namespace {

// OSMesa is opened when the first renderer is made, not linked: linked, libOSMesa brings
// LLVM into every steady-sim process (some 4e5 relocations, about 40 ms of start-up CPU)
// whether it renders or not. RTLD_GLOBAL, so that MuJoCo's GL loader finds its functions.
struct OsMesaApi {
  decltype(&OSMesaCreateContextExt) create_context_ext{nullptr};
  decltype(&OSMesaMakeCurrent) make_current{nullptr};
  decltype(&OSMesaDestroyContext) destroy_context{nullptr};
};

template <class F>
F symbol(void* library, const char* name) {
  void* f = dlsym(library, name);
  if (f == nullptr) throw std::runtime_error(std::string("libOSMesa has no ") + name);
  return reinterpret_cast<F>(f);
}

OsMesaApi load_osmesa() {
  void* library = nullptr;
  for (const char* name : {"libOSMesa.so.8", "libOSMesa.so"}) {
    library = dlopen(name, RTLD_NOW | RTLD_GLOBAL);
    if (library != nullptr) break;
  }
  if (library == nullptr) {
    const char* why = dlerror();
    throw std::runtime_error(std::string("OSMesa could not be loaded (libosmesa6): ") +
                             (why != nullptr ? why : "not found"));
  }
  OsMesaApi api;
  api.create_context_ext =
      symbol<decltype(api.create_context_ext)>(library, "OSMesaCreateContextExt");
  api.make_current = symbol<decltype(api.make_current)>(library, "OSMesaMakeCurrent");
  api.destroy_context = symbol<decltype(api.destroy_context)>(library, "OSMesaDestroyContext");
  return api;
}

// Loaded once (never closed: MuJoCo keeps pointers into it); a failed load is retried.
const OsMesaApi& osmesa() {
  static const OsMesaApi api = load_osmesa();
  return api;
}

}  // namespace

struct OffscreenRenderer::Impl {
  const mjModel* model{nullptr};
  OSMesaContext gl{nullptr};
  std::vector<std::uint8_t> gl_buffer;  // OSMesa's RGBA colour buffer (the default one)
  mjvScene scene{};
  mjvCamera camera{};
  mjvOption option{};
  mjrContext context{};
  mjrRect viewport{0, 0, 0, 0};
  std::vector<std::uint8_t> bottom_up;  // mjr_readPixels' rows, bottom first
};

OffscreenRenderer::OffscreenRenderer(const mjModel* model, const CameraView& view)
    : impl_(std::make_unique<Impl>()) {
  Impl& r = *impl_;
  r.model = model;
  const int w = model->vis.global.offwidth, h = model->vis.global.offheight;
  // An RGBA context with a 24-bit depth buffer and 8 stencil bits; its own colour buffer is
  // only there to make it current, MuJoCo draws into its off-screen framebuffer.
  const OsMesaApi& gl = osmesa();
  r.gl = gl.create_context_ext(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (r.gl == nullptr) throw std::runtime_error("OSMesa could not create a GL context");
  r.gl_buffer.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4, 0);
  if (!gl.make_current(r.gl, r.gl_buffer.data(), GL_UNSIGNED_BYTE, w, h)) {
    osmesa().destroy_context(r.gl);
    throw std::runtime_error("OSMesa could not make its GL context current");
  }
  mjv_defaultScene(&r.scene);
  mjv_defaultCamera(&r.camera);
  mjv_defaultOption(&r.option);
  mjr_defaultContext(&r.context);
  mjv_makeScene(model, &r.scene, 2000);
  mjr_makeContext(model, &r.context, mjFONTSCALE_150);
  mjr_setBuffer(mjFB_OFFSCREEN, &r.context);
  if (r.context.currentBuffer != mjFB_OFFSCREEN) {
    mjr_freeContext(&r.context);
    mjv_freeScene(&r.scene);
    osmesa().destroy_context(r.gl);
    throw std::runtime_error("MuJoCo has no off-screen framebuffer in the OSMesa context");
  }
  r.viewport = mjr_maxViewport(&r.context);
  r.camera.type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) r.camera.lookat[i] = view.lookat[i];
  r.camera.distance = view.distance;
  r.camera.azimuth = view.azimuth;
  r.camera.elevation = view.elevation;
  r.bottom_up.resize(static_cast<std::size_t>(r.viewport.width) *
                     static_cast<std::size_t>(r.viewport.height) * 3);
}

OffscreenRenderer::~OffscreenRenderer() {
  Impl& r = *impl_;
  mjr_freeContext(&r.context);
  mjv_freeScene(&r.scene);
  osmesa().destroy_context(r.gl);
}

int OffscreenRenderer::width() const noexcept { return impl_->viewport.width; }
int OffscreenRenderer::height() const noexcept { return impl_->viewport.height; }

void OffscreenRenderer::render(mjData* data, const std::string& top_left,
                               const std::string& bottom_left, Frame& out) {
  Impl& r = *impl_;
  // (mjData) => scene => off-screen framebuffer => pixels
  mjv_updateScene(r.model, data, &r.option, nullptr, &r.camera, mjCAT_ALL, &r.scene);
  mjr_render(r.viewport, &r.scene, &r.context);
  if (!top_left.empty()) {
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, r.viewport, top_left.c_str(), nullptr, &r.context);
  }
  if (!bottom_left.empty()) {
    mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, r.viewport, bottom_left.c_str(), nullptr,
                &r.context);
  }
  mjr_readPixels(r.bottom_up.data(), nullptr, r.viewport, &r.context);
  out.width = r.viewport.width;
  out.height = r.viewport.height;
  const auto row = static_cast<std::size_t>(out.width) * 3;
  out.rgb.resize(row * static_cast<std::size_t>(out.height));
  for (int y = 0; y < out.height; ++y) {
    const auto from = static_cast<std::size_t>(out.height - 1 - y) * row;
    std::copy_n(r.bottom_up.begin() + static_cast<std::ptrdiff_t>(from), row,
                out.rgb.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(y) * row));
  }
}

namespace {

std::string shell_quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string ffmpeg_input(int width, int height, double fps) {
  return "ffmpeg -hide_banner -loglevel error -y -f rawvideo -pix_fmt rgb24 -s " +
         std::to_string(width) + "x" + std::to_string(height) + " -r " + std::to_string(fps) +
         " -i - ";
}

}  // namespace

VideoEncoder::VideoEncoder(const std::string& path, int width, int height, double fps)
    : path_(path), width_(width), height_(height) {
  // H.264 in yuv420p needs even sizes; players expect it.
  const std::string cmd = ffmpeg_input(width, height, fps) +
                          "-c:v libx264 -preset veryfast -crf 23 -pix_fmt yuv420p "
                          "-vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' -movflags +faststart " +
                          shell_quoted(path);
  pipe_ = popen(cmd.c_str(), "w");
  if (pipe_ == nullptr) throw std::runtime_error(path + ": ffmpeg could not be started");
}

VideoEncoder::~VideoEncoder() {
  if (pipe_ != nullptr) pclose(pipe_);
}

void VideoEncoder::add(const Frame& frame) {
  if (pipe_ == nullptr) throw std::runtime_error(path_ + ": the video is already finished");
  if (frame.width != width_ || frame.height != height_) {
    throw std::runtime_error(path_ + ": frame of " + std::to_string(frame.width) + "x" +
                             std::to_string(frame.height) + ", the video is " +
                             std::to_string(width_) + "x" + std::to_string(height_));
  }
  if (std::fwrite(frame.rgb.data(), 1, frame.rgb.size(), pipe_) != frame.rgb.size()) {
    throw std::runtime_error(path_ + ": ffmpeg stopped reading frames");
  }
  ++frames_;
}

void VideoEncoder::finish() {
  if (pipe_ == nullptr) return;
  const int status = pclose(pipe_);
  pipe_ = nullptr;
  if (status != 0) {
    throw std::runtime_error(path_ + ": ffmpeg failed (status " + std::to_string(status) + ")");
  }
}

Frame downscaled(const Frame& f, int factor) {
  factor = std::max(factor, 1);
  Frame out;
  out.width = f.width / factor;
  out.height = f.height / factor;
  out.rgb.resize(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height) * 3);
  const auto at = [](const Frame& g, int x, int y, int c) {
    return (static_cast<std::size_t>(y) * static_cast<std::size_t>(g.width) +
            static_cast<std::size_t>(x)) *
               3 +
           static_cast<std::size_t>(c);
  };
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      for (int c = 0; c < 3; ++c) {
        int sum = 0;
        for (int dy = 0; dy < factor; ++dy) {
          for (int dx = 0; dx < factor; ++dx)
            sum += f.rgb[at(f, x * factor + dx, y * factor + dy, c)];
        }
        out.rgb[at(out, x, y, c)] = static_cast<std::uint8_t>(sum / (factor * factor));
      }
    }
  }
  return out;
}

void write_strip_png(const std::string& path, const std::vector<Frame>& frames) {
  if (frames.empty()) throw std::runtime_error(path + ": no frames for the strip");
  const int fw = frames.front().width, fh = frames.front().height;
  const int gap = 4;
  const int width = static_cast<int>(frames.size()) * (fw + gap) - gap;
  std::vector<std::uint8_t> strip(
      static_cast<std::size_t>(width) * static_cast<std::size_t>(fh) * 3, 255);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const Frame& f = frames[i];
    if (f.width != fw || f.height != fh) {
      throw std::runtime_error(path + ": key frames of different sizes");
    }
    const auto x0 = i * static_cast<std::size_t>(fw + gap);
    const auto row = static_cast<std::size_t>(fw) * 3;
    for (int y = 0; y < fh; ++y) {
      std::copy_n(
          f.rgb.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(y) * row), row,
          strip.begin() +
              static_cast<std::ptrdiff_t>(
                  (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + x0) * 3));
    }
  }
  const std::string cmd =
      ffmpeg_input(width, fh, 1.0) + "-frames:v 1 -update 1 " + shell_quoted(path);
  std::FILE* pipe = popen(cmd.c_str(), "w");
  if (pipe == nullptr) throw std::runtime_error(path + ": ffmpeg could not be started");
  const bool written = std::fwrite(strip.data(), 1, strip.size(), pipe) == strip.size();
  const int status = pclose(pipe);
  if (!written || status != 0) throw std::runtime_error(path + ": ffmpeg could not write the PNG");
}

double mean_abs_difference(const Frame& a, const Frame& b) {
  if (a.rgb.size() != b.rgb.size() || a.rgb.empty()) return 255.0;
  double sum = 0.0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) sum += std::abs(int(a.rgb[i]) - int(b.rgb[i]));
  return sum / static_cast<double>(a.rgb.size());
}

}  // namespace steady::sim
