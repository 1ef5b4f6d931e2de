// The walls as a mesh to look at (boundary/wall_mesh.hpp, docs/running.md "The tank in
// ParaView"): each plane is the part of it inside the domain box and in front of the other planes
// (the tank's outline, exactly), a moving wall is where its motion puts it, a solid is its whole
// surface; and the files of a run: walls_NNNNNN.vtp beside every snapshot, scene.pvd naming both.
#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <pugixml.hpp>
#include <string>

#include "boundary/wall_mesh.hpp"
#include "cli_run.hpp"
#include "shipped_case.hpp"
#include "sim/case_setup.hpp"

using houle::Vec;
using houle::WallMesh;
namespace fs = std::filesystem;

namespace {

template <int D> std::vector<Vec<D>> cell(const WallMesh<D>& m, std::size_t c) {
  const std::size_t begin = c == 0 ? 0 : m.offsets[c - 1];
  std::vector<Vec<D>> out;
  for (std::size_t k = begin; k < m.offsets[c]; ++k)
    out.push_back(m.points[m.connectivity[k]]);
  return out;
}

/// Area of a planar polygon in 3D (half the norm of the sum of the cross products).
double area(const std::vector<Vec<3>>& p) {
  Vec<3> s = Vec<3>::zero();
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Vec<3>& a = p[k];
    const Vec<3>& b = p[(k + 1) % p.size()];
    s += Vec<3>{{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
  }
  return 0.5 * houle::norm(s);
}

/// The walls of a shipped case at time t, clipped to its domain box (returned in lo, hi).
template <int D> WallMesh<D> mesh_of(const std::string& name, double t, Vec<D>& lo, Vec<D>& hi) {
  const houle::CaseConfig c = houle::test::shipped_case(name);
  houle::domain_box<D>(c, lo, hi);
  return houle::wall_mesh(houle::make_walls<D>(c), t, lo, hi);
}

} // namespace

// The dam break's tank: the floor from the left wall to the downstream wall, the two walls from
// the floor to the top of the domain box; nothing of a plane behind another.
TEST(WallMesh, TheDamBreakTankIsItsThreeWallsClippedToEachOther) {
  Vec<2> lo, hi;
  const WallMesh<2> m = mesh_of<2>("dam_break_2d.toml", 0.0, lo, hi);
  ASSERT_EQ(m.cells(), 3u);
  const double tol = 1e-12;
  for (std::size_t k = 0; k < 3; ++k) {
    const auto p = cell(m, k);
    ASSERT_EQ(p.size(), 2u);
    EXPECT_EQ(m.wall[k], static_cast<int>(k));
    const double x0 = std::min(p[0][0], p[1][0]), x1 = std::max(p[0][0], p[1][0]);
    const double z0 = std::min(p[0][1], p[1][1]), z1 = std::max(p[0][1], p[1][1]);
    if (k == 0) { // bottom
      EXPECT_NEAR(x0, 0.0, tol);
      EXPECT_NEAR(x1, 1.61, tol);
      EXPECT_NEAR(z0, 0.0, tol);
      EXPECT_NEAR(z1, 0.0, tol);
    } else { // left, downstream
      EXPECT_NEAR(x0, k == 1 ? 0.0 : 1.61, tol);
      EXPECT_NEAR(x1, x0, tol);
      EXPECT_NEAR(z0, 0.0, tol);
      EXPECT_NEAR(z1, hi[1], tol);
    }
  }
}

// The 3D dam break's five planes: the floor is the 0.6 x 0.2 m rectangle between the four
// sides, each side a rectangle from the floor to the box's top.
TEST(WallMesh, TheThreeDimensionalTankIsFiveRectangles) {
  Vec<3> lo, hi;
  const WallMesh<3> m = mesh_of<3>("dam_break_3d.toml", 0.0, lo, hi);
  ASSERT_EQ(m.cells(), 5u);
  EXPECT_EQ(cell(m, 0).size(), 4u);
  EXPECT_NEAR(area(cell(m, 0)), 0.6 * 0.2, 1e-12);
  EXPECT_NEAR(area(cell(m, 1)), 0.2 * hi[2], 1e-12); // back, x = 0
  EXPECT_NEAR(area(cell(m, 2)), 0.2 * hi[2], 1e-12); // front, x = 0.6
  EXPECT_NEAR(area(cell(m, 3)), 0.6 * hi[2], 1e-12); // side_left, y = 0
  EXPECT_NEAR(area(cell(m, 4)), 0.6 * hi[2], 1e-12);
  for (const auto& p : cell(m, 0))
    EXPECT_NEAR(p[2], 0.0, 1e-12);
}

// The flume's paddle is drawn where its motion puts it; the floor follows it.
TEST(WallMesh, AMovingWallIsWhereItsMotionPutsIt) {
  const houle::CaseConfig c = houle::test::shipped_case("wave_flume_2d.toml");
  Vec<2> lo, hi;
  houle::domain_box<2>(c, lo, hi);
  const auto walls = houle::make_walls<2>(c);
  for (const double t : {0.0, 2.1, 3.3}) {
    const WallMesh<2> m = houle::wall_mesh(walls, t, lo, hi);
    const double x = walls[1].at(t).point[0]; // the paddle
    ASSERT_EQ(m.wall[1], 1);
    for (const auto& p : cell(m, 1))
      EXPECT_NEAR(p[0], x, 1e-12) << "t = " << t;
    const auto floor = cell(m, 0);
    EXPECT_NEAR(std::min(floor[0][0], floor[1][0]), x, 1e-12) << "t = " << t;
  }
  EXPECT_GT(std::abs(walls[1].at(3.3).point[0]), 1e-3) << "the paddle must have moved";
}

// A solid is its whole outline: the obstacle's four edges.
TEST(WallMesh, ASolidIsItsSurface) {
  const houle::CaseConfig c = houle::test::shipped_case("dam_break_obstacle_2d.toml");
  Vec<2> lo, hi;
  houle::domain_box<2>(c, lo, hi);
  const auto walls = houle::make_walls<2>(c);
  const WallMesh<2> m = houle::wall_mesh(walls, 0.0, lo, hi);
  std::size_t edges = 0;
  double length = 0.0;
  for (std::size_t k = 0; k < m.cells(); ++k)
    if (!walls[static_cast<std::size_t>(m.wall[k])].is_plane()) {
      ++edges;
      const auto p = cell(m, k);
      length += houle::norm(p[1] - p[0]);
    }
  const auto& s = *walls.back().solid;
  EXPECT_EQ(edges, 4u);
  EXPECT_NEAR(length, 2.0 * (s.hi()[0] - s.lo()[0] + s.hi()[1] - s.lo()[1]), 1e-12);
}

// A run's files: a walls file beside every snapshot, with the tank's three lines, and
// scene.pvd naming the particles (part 0) and the walls (part 1) at each snapshot's time.
TEST(WallMesh, ARunWritesTheTankBesideEverySnapshot) {
  const fs::path out = fs::temp_directory_path() / "houle_wall_mesh_run";
  fs::remove_all(out);
  const auto r = houle::test::houle_cli(
      "run " + (houle::test::source_dir() / "cases/dam_break_2d.toml").string() + " --out " +
      out.string() +
      " --threads 1 --set simulation.dx=0.02 --set simulation.t_end=0.01"
      " --set output.interval=0.005");
  ASSERT_EQ(r.code, 0) << r.output;
  pugi::xml_document scene;
  ASSERT_TRUE(scene.load_file((out / "scene.pvd").c_str()));
  std::vector<std::string> parts[2];
  for (const auto& d : scene.child("VTKFile").child("Collection").children("DataSet"))
    parts[d.attribute("part").as_int()].push_back(d.attribute("file").value());
  ASSERT_EQ(parts[0].size(), 3u); // t = 0, 0.005, 0.01
  ASSERT_EQ(parts[1].size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(parts[0][k], "particles_00000" + std::to_string(k) + ".vtu");
    pugi::xml_document walls;
    ASSERT_TRUE(walls.load_file((out / parts[1][k]).c_str())) << parts[1][k];
    const auto piece = walls.child("VTKFile").child("PolyData").child("Piece");
    EXPECT_EQ(piece.attribute("NumberOfLines").as_int(), 3) << parts[1][k];
  }
}
