#pragma once
// The viewer's camera (thesis 4.2.3): the standard views, orbit, pan, zoom, fit,
// perspective or orthographic. World frame: right-handed, z up, mm.

#include <optional>
#include <string_view>

#include <Eigen/Geometry>

#include "ukms/math/types.hpp"

namespace ukms::render {

/// iso; front = XZ plane (looking along +y); side = YZ plane (looking along -x);
/// top = XY plane (looking along -z).
enum class StandardView { iso, front, side, top };
std::string_view to_string(StandardView v);
std::optional<StandardView> parse_standard_view(std::string_view s);

/// A ray in world coordinates (mm); `direction` is unit length.
struct Ray {
  Vector3 origin;
  Vector3 direction;
};

class Camera {
 public:
  Camera();

  void set_view(StandardView v);
  /// Azimuth about world z and elevation above the XY plane (rad) of the eye, seen
  /// from the target.
  void set_angles(double azimuth, double elevation);
  double azimuth() const { return azimuth_; }
  double elevation() const { return elevation_; }

  void set_target(const Vector3& target) { target_ = target; }
  const Vector3& target() const { return target_; }
  /// Eye to target (mm); also sets the orthographic view height.
  void set_distance(double mm);
  double distance() const { return distance_; }

  void set_perspective(bool on) { perspective_ = on; }
  bool perspective() const { return perspective_; }

  /// Rotates the eye about the target (rad); elevation stays within +-89.9 deg of
  /// the horizon unless it already is a top view.
  void orbit(double d_azimuth, double d_elevation);
  /// Moves target and eye by a fraction of the visible height (screen x right, y up).
  void pan(double fraction_right, double fraction_up);
  /// factor > 1 moves closer (zoom in).
  void zoom(double factor);
  /// Frames a world-aligned box so that it fills the view at this aspect (w / h).
  void fit(const Eigen::AlignedBox3d& box, double aspect);

  Vector3 eye() const;
  Vector3 forward() const;  ///< unit, from the eye to the target
  Vector3 right() const;    ///< unit, screen x
  Vector3 up() const;       ///< unit, screen y

  Eigen::Matrix4d view_matrix() const;
  Eigen::Matrix4d projection_matrix(double aspect) const;

  /// Pixel coordinates (x right, y down, origin top left) of a world point, or
  /// nullopt when it is behind the eye.
  std::optional<Eigen::Vector2d> project(const Vector3& world, int width, int height) const;
  /// The ray through a pixel (x right, y down).
  Ray ray_through(double px, double py, int width, int height) const;

  /// Visible height at the target (mm): for orthographic projection and panning.
  double view_height() const;

 private:
  Vector3 target_ = Vector3::Zero();
  double distance_ = 5000.0;
  double azimuth_ = 0.0;
  double elevation_ = 0.0;
  bool perspective_ = true;
  double fov_y_ = 0.7;  // rad (about 40 deg)
};

}  // namespace ukms::render
