// Motion-related parts of a body: orientation, angular velocity, inertia,
// prescribed motion, free degrees of freedom.
#include <Eigen/Cholesky>
#include <cmath>
#include <numbers>

#include "configs/body_sections.h"

namespace floatsph {
namespace {

constexpr Real kDegree = std::numbers::pi_v<Real> / 180;

}  // namespace

Vec3 read_angular_velocity(const Field& field, int dimension) {
  if (dimension == 2) {
    if (!field.is_scalar()) {
      field.fail("expected a number in 2D (rad/s, counter-clockwise) (got " + field.shown() + ")");
    }
    return Vec3(0, -field.real(), 0);
  }
  return field.point(3);
}

Quat read_orientation(const Field& field) {
  if (field.is_map()) {
    MapReader m(field, {"quaternion", "angles_deg"});
    m.exclusive("quaternion", "angles_deg");
    if (auto q = m.find("quaternion")) {
      const std::vector<Real> v = q->numbers();
      q->require(v.size() == 4, "expected [w, x, y, z]");
      Quat out(v[0], v[1], v[2], v[3]);
      q->require(out.norm() > 1e-12, "must not be zero");
      if (std::abs(out.norm() - 1) > 1e-14) out.normalize();  // keep a written unit one exact
      return out;
    }
    return read_orientation(m.required("angles_deg"));
  }
  const Vec3 a = field.point(3) * kDegree;
  return Quat(Eigen::AngleAxis<Real>(a.z(), Vec3::UnitZ()) *
              Eigen::AngleAxis<Real>(a.y(), Vec3::UnitY()) *
              Eigen::AngleAxis<Real>(a.x(), Vec3::UnitX()));
}

Mat3 read_inertia(const Field& field, int dimension) {
  Mat3 inertia = Mat3::Zero();
  if (dimension == 2) {
    if (!field.is_scalar())
      field.fail("expected a number in 2D (I_yy per metre) (got " + field.shown() + ")");
    const Real iyy = field.real();
    field.require(iyy > 0, "must be > 0");
    // A 2D body turns about y only (both engines lock x and z), but both
    // invert all three principal moments: the x and z ones, which never act,
    // are set to I_yy so that the tensor is positive definite.
    return iyy * Mat3::Identity();
  }
  const auto rows = field.items();
  if (rows.size() == 3 && rows[0].is_scalar()) {
    inertia.diagonal() = field.point(3);
  } else {
    field.require(rows.size() == 3, "expected [Ixx, Iyy, Izz] or 3 rows of 3 numbers");
    for (int i = 0; i < 3; ++i) inertia.row(i) = rows[i].point(3).transpose();
    const Real scale = inertia.cwiseAbs().maxCoeff();
    field.require((inertia - inertia.transpose()).cwiseAbs().maxCoeff() <= 1e-9 * scale,
                  "must be symmetric");
  }
  field.require(Eigen::LLT<Mat3>(inertia).info() == Eigen::Success, "must be positive definite");
  return inertia;
}

PrescribedMotionConfig read_prescribed(const Field& field, int dimension) {
  MapReader m(field, {"type", "amplitude", "period", "phase", "ramp", "table"});
  PrescribedMotionConfig p;
  p.type = m.choice("type", PrescribedKind::ConstantVelocity);
  switch (p.type) {
    case PrescribedKind::ConstantVelocity:
      m.only({"type"}, "a constant prescribed motion (it uses the body's velocity)");
      break;
    case PrescribedKind::Sinusoid: {
      m.only({"type", "amplitude", "period", "phase", "ramp"}, "a sinusoid prescribed motion");
      p.amplitude = m.required("amplitude").point(dimension);
      const Field period = m.required("period");
      p.period = period.real();
      period.require(p.period > 0, "must be > 0");
      p.phase = m.real("phase", 0);
      if (m.has("ramp")) {
        const Field ramp = m.at("ramp");
        p.ramp = ramp.real();
        ramp.require(p.ramp >= 0, "must be >= 0");
      }
      break;
    }
    case PrescribedKind::VelocityTable: {
      m.only({"type", "table"}, "a table prescribed motion");
      const Field table = m.required("table");
      const std::string form = dimension == 2 ? "[t, vx, vz]" : "[t, vx, vy, vz]";
      for (const auto& row : table.items()) {
        const std::vector<Real> v = row.numbers();
        row.require(v.size() == static_cast<std::size_t>(1 + dimension), "expected a row " + form);
        VelocitySample s;
        s.t = v[0];
        s.velocity = dimension == 2 ? Vec3(v[1], 0, v[2]) : Vec3(v[1], v[2], v[3]);
        if (p.table.empty()) {
          row.require(s.t >= 0, "the first time must be >= 0");
        } else {
          row.require(s.t > p.table.back().t, "times must increase from row to row");
        }
        p.table.push_back(s);
      }
      table.require(!p.table.empty(), "needs at least one row " + form);
      break;
    }
  }
  return p;
}

DofMask default_dofs(int dimension) {
  DofMask d;
  if (dimension == 2) d.y = d.rx = d.rz = false;
  return d;
}

DofMask read_dofs(const Field& field, int dimension) {
  DofMask d{false, false, false, false, false, false};
  const std::vector<std::string> allowed =
      dimension == 2 ? std::vector<std::string>{"x", "z", "ry"}
                     : std::vector<std::string>{"x", "y", "z", "rx", "ry", "rz"};
  bool* flags[] = {&d.x, &d.y, &d.z, &d.rx, &d.ry, &d.rz};
  const char* names[] = {"x", "y", "z", "rx", "ry", "rz"};
  for (const auto& item : field.items()) {
    const std::string name = item.text();
    bool ok = false;
    for (const auto& a : allowed) ok = ok || a == name;
    if (!ok) fail_choice(item, name, allowed);
    for (int i = 0; i < 6; ++i) {
      if (name != names[i]) continue;
      if (*flags[i]) item.fail("degree of freedom '" + name + "' is listed twice");
      *flags[i] = true;
    }
  }
  return d;
}

}  // namespace floatsph
