#pragma once
// A view of the arm: MuJoCo's own renderer in an off-screen OSMesa context (no display
// needed), frames piped raw into Debian's ffmpeg for an MP4, and a strip of key frames as a
// PNG. Nothing here runs inside the simulation's timing: the caller renders between cycles.
//
//   (mjModel, mjData) => OffscreenRenderer::render => RGB frame (rows top to bottom)
//   frames => VideoEncoder (ffmpeg: rawvideo rgb24 => H.264 MP4)
//   key frames => write_strip_png (side by side, ffmpeg: rawvideo => PNG)
//
// The frame size is the model's <visual><global offwidth offheight> (640x480 by default).

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

struct mjModel_;
struct mjData_;

namespace steady::sim {

/// An RGB image, 3 bytes a pixel, rows from the top.
struct Frame {
  int width{0};
  int height{0};
  std::vector<std::uint8_t> rgb;
};

/// Where the free camera looks from.
struct CameraView {
  double lookat[3]{0.30, 0.0, 0.32};  ///< [m], between the shoulder and the probe
  double distance{1.5};               ///< [m]
  double azimuth{60.0};               ///< [deg]: from the front left (−y, −x side)
  double elevation{-15.0};            ///< [deg]
};

class OffscreenRenderer {
 public:
  /// Creates the OSMesa context and MuJoCo's scene and GPU-side context for `model`. Throws
  /// std::runtime_error when the context cannot be made.
  OffscreenRenderer(const mjModel_* model, const CameraView& view = {});
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  int width() const noexcept;
  int height() const noexcept;
  /// Renders the state in `data` with `top_left` and `bottom_left` written over the image.
  void render(mjData_* data, const std::string& top_left, const std::string& bottom_left,
              Frame& out);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// An MP4 written by ffmpeg from raw frames on its standard input.
class VideoEncoder {
 public:
  /// Starts ffmpeg. Throws std::runtime_error when it cannot be started.
  VideoEncoder(const std::string& path, int width, int height, double fps);
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  /// Appends a frame of the encoder's size. Throws std::runtime_error when ffmpeg has gone.
  void add(const Frame& frame);
  /// Closes the pipe and waits for ffmpeg. Throws std::runtime_error on its failure.
  void finish();
  std::size_t frames() const noexcept { return frames_; }

 private:
  std::string path_;
  int width_;
  int height_;
  std::FILE* pipe_{nullptr};
  std::size_t frames_{0};
};

/// The frame scaled down by an integer factor (a box filter).
Frame downscaled(const Frame& frame, int factor);

/// The frames (of one size) side by side, 4 white columns apart, as a PNG written by ffmpeg.
/// Throws std::runtime_error naming the file when that fails.
void write_strip_png(const std::string& path, const std::vector<Frame>& frames);

/// The mean absolute difference of two frames of one size, per byte (0..255).
double mean_abs_difference(const Frame& a, const Frame& b);

}  // namespace steady::sim
