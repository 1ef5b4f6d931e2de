// Solids of any shape (src/boundary/solid.hpp, docs/geometry.md): the geometry queries against
// exact answers (inside or not, the nearest surface point and its normal, area and volume, the
// faces a floor hides), the errors of a geometry that cannot be a solid, the wall particles laid
// in a solid, the safeguard's reflection out of one, and still water over a submerged box.
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <gtest/gtest.h>
#include <string>
#include <vector>

#include "boundary/ghosts.hpp"
#include "boundary/solid.hpp"
#include "boundary/wall_particles.hpp"
#include "io/case_file.hpp"
#include "probes/diagnostics.hpp"
#include "probes/pressure_probe.hpp"
#include "sim/case_setup.hpp"
#include "temp_dir.hpp"

namespace houle {
namespace {

Vec<2> v2(double x, double z) {
  return Vec<2>{{x, z}};
}
Vec<3> v3(double x, double y, double z) {
  return Vec<3>{{x, y, z}};
}

/// The message of the SolidError f throws (and a failure when it throws none).
template <class F> std::string solid_error(F&& f) {
  try {
    f();
  } catch (const SolidError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no SolidError";
  return {};
}

// An L-shaped (concave) polygon: [0, 2] x [0, 1] plus [0, 1] x [1, 2], given clockwise.
std::vector<Vec<2>> l_shape() {
  return {v2(0, 0), v2(0, 2), v2(1, 2), v2(1, 1), v2(2, 1), v2(2, 0)};
}

TEST(SolidTest, PolygonSideNearestPointAndArea) {
  const Solid<2> s = polygon_solid(l_shape());
  EXPECT_EQ(s.faces(), 6U);
  EXPECT_NEAR(s.measure(), 3.0, 1e-14);
  EXPECT_EQ(s.lo(), v2(0, 0));
  EXPECT_EQ(s.hi(), v2(2, 2));
  EXPECT_TRUE(s.contains(v2(0.5, 1.5)));
  EXPECT_TRUE(s.contains(v2(1.5, 0.5)));
  EXPECT_FALSE(s.contains(v2(1.5, 1.5))); // the notch
  EXPECT_FALSE(s.contains(v2(-0.1, 0.5)));
  // Inside, 0.1 below the top of the right arm: the nearest point is on it, normal up.
  SurfacePoint<2> n = s.nearest(v2(1.6, 0.9));
  EXPECT_NEAR(n.distance, -0.1, 1e-14);
  EXPECT_NEAR(n.point[0], 1.6, 1e-14);
  EXPECT_NEAR(n.point[1], 1.0, 1e-14);
  EXPECT_NEAR(n.normal[1], 1.0, 1e-14);
  // In the notch, near its concave corner (1, 1): the nearer of its two faces.
  n = s.nearest(v2(1.05, 1.2));
  EXPECT_NEAR(n.distance, 0.05, 1e-14);
  EXPECT_NEAR(n.normal[0], 1.0, 1e-14);
  // Outside, off the convex corner (2, 1): the corner, the normal along the diagonal.
  n = s.nearest(v2(2.3, 1.4));
  EXPECT_NEAR(n.distance, 0.5, 1e-14);
  EXPECT_NEAR(n.normal[0], 0.6, 1e-14);
  EXPECT_NEAR(n.normal[1], 0.8, 1e-14);
}

TEST(SolidTest, PolygonThatIsNotSimpleIsRefusedNamingTheEdges) {
  // A bow tie: edge 1 (vertices 1 to 2) crosses edge 3 (vertices 3 to 4).
  const std::string m = solid_error([] {
    (void)polygon_solid({v2(0, 0), v2(1, 1), v2(1, 0), v2(0, 1)});
  });
  EXPECT_NE(m.find("not simple"), std::string::npos) << m;
  EXPECT_NE(m.find("edge 1 (vertices 1 to 2) meets edge 3 (vertices 3 to 4)"), std::string::npos)
      << m;
  EXPECT_NE(solid_error([] {
              (void)polygon_solid({v2(0, 0), v2(1, 1)});
            }).find("at least 3"),
            std::string::npos);
  // The first vertex repeated at the end: named as such, not as crossing edges.
  const std::string closed = solid_error([] {
    (void)polygon_solid({v2(0, 0), v2(1, 0), v2(1, 1), v2(0, 1), v2(0, 0)});
  });
  EXPECT_NE(closed.find("two equal vertices in a row (5 and 1"), std::string::npos) << closed;
}

TEST(SolidTest, BoxIsAClosedSurfaceWithTheBoxsVolume) {
  const Solid<3> b = box_solid<3>(v3(0, 0, 0), v3(0.4, 0.2, 0.1));
  EXPECT_EQ(b.faces(), 12U);
  EXPECT_NEAR(b.measure(), 0.4 * 0.2 * 0.1, 1e-15);
  EXPECT_TRUE(b.contains(v3(0.2, 0.1, 0.05)));
  EXPECT_FALSE(b.contains(v3(0.2, 0.1, 0.15)));
  EXPECT_FALSE(b.contains(v3(0.45, 0.1, 0.05)));
  // 0.02 under the top face: nearest point above, outward normal up.
  const SurfacePoint<3> n = b.nearest(v3(0.3, 0.1, 0.08));
  EXPECT_NEAR(n.distance, -0.02, 1e-14);
  EXPECT_NEAR(n.normal[2], 1.0, 1e-12);
  EXPECT_NEAR(n.point[2], 0.1, 1e-14);
  const Solid<2> r = box_solid<2>(v2(0, 0), v2(0.4, 0.1));
  EXPECT_NEAR(r.measure(), 0.04, 1e-15);
  EXPECT_NE(solid_error([] { (void)box_solid<2>(v2(0, 0), v2(0.4, 0.0)); }).find("min < max"),
            std::string::npos);
}

TEST(SolidTest, OpenOrDegenerateMeshIsRefusedNamingTheTriangle) {
  // A tetrahedron without its fourth face.
  const std::vector<Vec<3>> v{v3(0, 0, 0), v3(1, 0, 0), v3(0, 1, 0), v3(0, 0, 1)};
  const std::string open = solid_error([&] {
    (void)mesh_solid(v, {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}});
  });
  EXPECT_NE(open.find("not closed"), std::string::npos) << open;
  EXPECT_NE(open.find("triangle "), std::string::npos) << open;
  const std::string flat = solid_error([&] {
    (void)mesh_solid({v3(0, 0, 0), v3(1, 0, 0), v3(2, 0, 0)}, {{0, 1, 2}});
  });
  EXPECT_NE(flat.find("triangle 1 is degenerate"), std::string::npos) << flat;
  const Solid<3> tet = mesh_solid(v, {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}});
  EXPECT_NEAR(tet.measure(), 1.0 / 6.0, 1e-15);
  EXPECT_TRUE(tet.contains(v3(0.1, 0.1, 0.1)));
  EXPECT_FALSE(tet.contains(v3(0.5, 0.5, 0.5)));
}

/// Writes the unit tetrahedron as an ASCII STL file.
void write_ascii_tetrahedron(const std::string& path) {
  std::ofstream f(path);
  const std::array<std::array<int, 3>, 4> tris{{{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}};
  const double p[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  f << "solid tet\n";
  for (const auto& t : tris) {
    f << " facet normal 0 0 0\n  outer loop\n";
    for (int k : t)
      f << "   vertex " << p[k][0] << " " << p[k][1] << " " << p[k][2] << "\n";
    f << "  endloop\n endfacet\n";
  }
  f << "endsolid tet\n";
}

/// Writes a box [0, 1]^3 as a binary STL file.
void write_binary_cube(const std::string& path) {
  std::ofstream f(path, std::ios::binary);
  char header[80] = {};
  f.write(header, 80);
  const std::uint32_t count = 12;
  f.write(reinterpret_cast<const char*>(&count), 4);
  const int quads[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                           {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
  const auto corner = [](int c, int k) { return static_cast<float>((c >> k) & 1); };
  for (const auto& q : quads)
    for (const auto& t :
         {std::array<int, 3>{q[0], q[1], q[2]}, std::array<int, 3>{q[0], q[2], q[3]}}) {
      const float normal[3] = {0, 0, 0};
      f.write(reinterpret_cast<const char*>(normal), 12);
      for (int c : t)
        for (int k = 0; k < 3; ++k) {
          const float x = corner(c, k);
          f.write(reinterpret_cast<const char*>(&x), 4);
        }
      const std::uint16_t attribute = 0;
      f.write(reinterpret_cast<const char*>(&attribute), 2);
    }
}

TEST(SolidTest, StlFilesAsciiAndBinaryAreReadScaledAndOffset) {
  test::TempDir dir("stl");
  const std::string tet = (dir.path() / "tet.stl").string();
  const std::string cube = (dir.path() / "cube.stl").string();
  write_ascii_tetrahedron(tet);
  write_binary_cube(cube);
  const Solid<3> t = stl_solid(tet, 2.0, v3(1, 0, 0));
  EXPECT_NEAR(t.measure(), 8.0 / 6.0, 1e-12);
  EXPECT_NEAR(t.lo()[0], 1.0, 1e-12);
  EXPECT_NEAR(t.hi()[0], 3.0, 1e-12);
  EXPECT_TRUE(t.contains(v3(1.2, 0.2, 0.2)));
  const Solid<3> c = stl_solid(cube, 0.5, v3(0, 0, 0));
  EXPECT_EQ(c.faces(), 12U);
  EXPECT_NEAR(c.measure(), 0.125, 1e-12);
  EXPECT_NE(solid_error([&] {
              (void)stl_solid((dir.path() / "none.stl").string(), 1.0, {});
            }).find("does not exist"),
            std::string::npos);
  const std::string junk = (dir.path() / "junk.stl").string();
  std::ofstream(junk) << "this is not an STL file\n";
  const std::string m = solid_error([&] { (void)stl_solid(junk, 1.0, {}); });
  EXPECT_NE(m.find("junk.stl"), std::string::npos) << m;
}

TEST(SolidTest, FacesOnTheFloorAreNotWetted) {
  // A box on the floor z = 0: inside, near the middle of its base, the nearest wetted face is
  // a side (0.03 away) or the top, not the base it stands on (0.01 away).
  const Solid<2> b = box_solid<2>(v2(0.0, 0.0), v2(0.1, 0.05)).wetted({{v2(0, 0), v2(0, 1)}});
  SurfacePoint<2> n = b.nearest(v2(0.03, 0.01));
  EXPECT_NEAR(n.distance, -0.03, 1e-14);
  EXPECT_NEAR(n.normal[0], -1.0, 1e-14);
  EXPECT_TRUE(b.contains(v2(0.03, 0.01)));
  const Solid<3> c =
      box_solid<3>(v3(0, 0, 0), v3(0.1, 0.1, 0.05)).wetted({{v3(0, 0, 0), v3(0, 0, 1)}});
  const SurfacePoint<3> m = c.nearest(v3(0.05, 0.03, 0.01));
  EXPECT_NEAR(m.distance, -0.03, 1e-12);
  EXPECT_NEAR(m.normal[1], -1.0, 1e-12);
  // A box sunk 0.1 m into the floor: its side triangles cross the floor plane and stay wetted
  // whole (none of them is dropped for a centroid below the floor), its base is dry.
  const Solid<3> sunk =
      box_solid<3>(v3(0, 0, -0.1), v3(0.1, 0.1, 0.15)).wetted({{v3(0, 0, 0), v3(0, 0, 1)}});
  for (const Vec<3>& x : {v3(0.01, 0.05, 0.01), v3(0.09, 0.05, 0.01), v3(0.05, 0.01, 0.01),
                          v3(0.05, 0.09, 0.01), v3(0.05, 0.05, 0.14)}) {
    const SurfacePoint<3> s = sunk.nearest(x);
    EXPECT_NEAR(s.distance, -0.01, 1e-12) << x[0] << " " << x[1] << " " << x[2];
  }
}

TEST(SolidTest, SelfIntersectingMeshIsRefused) {
  // Two tetrahedra crossing each other, given as one surface.
  const std::vector<Vec<3>> v{v3(0, 0, 0),       v3(1, 0, 0),       v3(0, 1, 0),
                              v3(0, 0, 1),       v3(0.2, 0.2, 0.2), v3(1.2, 0.2, 0.2),
                              v3(0.2, 1.2, 0.2), v3(0.2, 0.2, 1.2)};
  const std::vector<std::array<std::size_t, 3>> t{{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3},
                                                  {4, 5, 6}, {4, 5, 7}, {4, 6, 7}, {5, 6, 7}};
  const std::string m = solid_error([&] { (void)mesh_solid(v, t); });
  EXPECT_NE(m.find("intersects itself"), std::string::npos) << m;
}

/// The walls of a 2D tank [0, 1] with a floor, and a box [0.4, 0.52] x [0, 0.06] on the floor.
std::vector<Wall<2>> tank_with_box() {
  std::vector<Wall<2>> w(3);
  w[0] = {"bottom", v2(0, 0), v2(0, 1), v2(0, 1), nullptr};
  w[1] = {"left", v2(0, 0), v2(1, 0), v2(1, 0), nullptr};
  w[2].name = "box";
  w[2].point0 = v2(0.4, 0.0);
  w[2].solid =
      std::make_shared<const Solid<2>>(box_solid<2>(v2(0.4, 0.0), v2(0.52, 0.06))
                                           .wetted({{v2(0, 0), v2(0, 1)}, {v2(0, 0), v2(1, 0)}}));
  return w;
}

TEST(WallParticlesTest, SolidIsFilledNearItsWettedSurface) {
  // dx = 0.01, depth 0.03: the box's 12 x 6 lattice points, less those 3 dx or more from its
  // sides and top (columns 3..8 of rows 0..2): 72 - 18 = 54.
  const double dx = 0.01, depth = 0.03;
  const auto walls = tank_with_box();
  const WallParticles<2> wp = lay_wall_particles(walls, dx, depth, v2(0, 0), v2(1, 0.5));
  std::size_t in_box = 0;
  for (std::size_t j = 0; j < wp.size(); ++j) {
    if (wp.wall[j] != 2) continue;
    ++in_box;
    const Vec<2>& x = wp.offset[j];
    EXPECT_TRUE(walls[2].solid->contains(x));
    const SurfacePoint<2> s = walls[2].solid->nearest(x);
    EXPECT_LT(-s.distance, depth);
    // Lattice anchored at the box's corner: dx/2 off its faces.
    EXPECT_NEAR(std::fmod(x[0] - 0.4, dx), 0.5 * dx, 1e-12);
    EXPECT_NEAR(std::fmod(x[1], dx), 0.5 * dx, 1e-12);
    EXPECT_NEAR(norm(wp.normal[j]), 1.0, 1e-12);
  }
  EXPECT_EQ(in_box, 54U);
  // The floor runs on under the box: its lattice is whole.
  std::size_t floor = 0;
  for (std::size_t j = 0; j < wp.size(); ++j)
    floor += wp.wall[j] == 0;
  EXPECT_EQ(floor, 3U * 106U); // x = -0.025, ..., 1.025 in (-0.03, 1.03), 3 layers
}

TEST(WallParticlesTest, SafeguardSendsAParticleOutOfASolid) {
  const auto walls = tank_with_box();
  std::vector<WallState<2>> states;
  for (const auto& w : walls)
    states.push_back(w.at(0.0));
  ParticleSet<2> p;
  p.push_back(v2(0.45, 0.058), v2(0.3, -1.0), 1000.0, 0.1); // 2 mm into the top, going down
  CrossingStats stats{std::vector<std::uint64_t>(3, 0), 0.0};
  std::vector<Vec<2>> impulse(3, Vec<2>::zero());
  EXPECT_EQ(reflect_crossings(p, states, &stats, &impulse), 1U);
  EXPECT_NEAR(p.pos[0][0], 0.45, 1e-14);
  EXPECT_NEAR(p.pos[0][1], 0.062, 1e-14);
  EXPECT_NEAR(p.vel[0][1], 1.0, 1e-14);
  EXPECT_NEAR(p.vel[0][0], 0.3, 1e-14);
  EXPECT_EQ(stats.per_wall[2], 1U);
  EXPECT_NEAR(stats.max_depth, 0.002, 1e-14);
  EXPECT_NEAR(impulse[2][1], 0.2, 1e-14); // m du = 0.1 kg x 2 m/s
  EXPECT_FALSE(behind_wall(states[2], p.pos[0]));
}

// Still water over a submerged box (issue: walls of any shape, "still water in a tank with a
// submerged box"): 0.6 m x 0.3 m of water, dx = 0.02 m (H/dx = 15), a box 0.2 m x 0.1 m on the
// floor in the middle, wall particles with delta-SPH of the linear jump, to t sqrt(g/H) = 20.
// The water around and over the box must stay at rest with the hydrostatic pressure and keep its
// energy. Measured (this test prints them; means and maxima over the samples after t = 2.5 s):
// pressure over the box +0.47 %, at the bottom beside it +0.61 %, max |u| 1.16 % sqrt(gH), total
// energy at most +6.0e-5 of its initial value, no crossing. The bounds, 1 %, 1.5 % sqrt(gH) and
// 1e-4, are the plain tank's with wall particles (docs/validation/wall-particles.md: +0.63 %,
// 1.20 %, +8.6e-5 at t sqrt(g/H) = 100): the box costs nothing measurable. The scheme issue's
// targets (0.5 %, 0.3 % sqrt(gH)) are not met by the wall particles in either tank.
const char* kBoxTank = R"([simulation]
dimension = 2
dx = 0.02
t_end = 3.5
[scheme]
wall_model = "particles"
density_diffusion = "delta"
flux_jump = "linear"
[[fluid]]
min = [0.0, 0.0]
max = [0.2, 0.3]
[[fluid]]
min = [0.4, 0.0]
max = [0.6, 0.3]
[[fluid]]
min = [0.2, 0.1]
max = [0.4, 0.3]
[[wall]]
name = "bottom"
point = [0.0, 0.0]
normal = [0.0, 1.0]
[[wall]]
name = "left"
point = [0.0, 0.0]
normal = [1.0, 0.0]
[[wall]]
name = "right"
point = [0.6, 0.0]
normal = [-1.0, 0.0]
[[solid]]
name = "box"
min = [0.2, 0.0]
max = [0.4, 0.1]
)";

TEST(WallParticlesTest, StillWaterOverASubmergedBoxStaysAtRest) {
  const CaseConfig c = parse_case(kBoxTank, "box_tank.toml");
  Solver<2> s = make_solver<2>(c);
  const double rho_g = 1000.0 * 9.81, c_wave = std::sqrt(9.81 * 0.3);
  const double e0 = compute_diagnostics(s.particles(), s.eos(), s.gravity()).total();
  double max_speed = 0.0, p_over = 0.0, p_side = 0.0, energy_max = e0;
  int samples = 0;
  while (s.time() < c.simulation.t_end) {
    s.step(c.simulation.t_end);
    if (s.step_count() % 50 != 0 || s.time() < 2.5) continue;
    const Diagnostics d = compute_diagnostics(s.particles(), s.eos(), s.gravity());
    max_speed = std::max(max_speed, d.max_speed);
    energy_max = std::max(energy_max, d.total());
    const auto& v = s.build_view(s.time());
    p_over += probe_pressure(v, s.kernel(), v2(0.3, 0.15));
    p_side += probe_pressure(v, s.kernel(), v2(0.1, 0.01));
    ++samples;
  }
  ASSERT_GT(samples, 10);
  p_over /= samples;
  p_side /= samples;
  const double over = p_over / (rho_g * 0.15) - 1.0, side = p_side / (rho_g * 0.29) - 1.0;
  std::printf("box tank: p over the box %+.3f %%, p beside it %+.3f %%, max |u| %.2f %% of "
              "sqrt(gH), energy %+.2e, crossings %llu\n",
              100 * over, 100 * side, 100 * max_speed / c_wave, (energy_max - e0) / e0,
              static_cast<unsigned long long>(s.wall_crossings()));
  EXPECT_LT(std::abs(over), 0.01);
  EXPECT_LT(std::abs(side), 0.01);
  EXPECT_LT(max_speed, 0.015 * c_wave);
  EXPECT_LT((energy_max - e0) / e0, 1e-4);
  EXPECT_EQ(s.wall_crossings(), 0U);
  for (const Vec<2>& x : s.particles().pos)
    EXPECT_FALSE(s.walls()[3].solid->contains(x));
}

} // namespace
} // namespace houle
