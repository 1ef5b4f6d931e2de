// The .vtu reader against the writer: every array of every type the writer knows comes back with
// the same values bit for bit (all are exact in double), 2D positions padded with z = 0, raw or
// zlib-compressed; and a damaged file (any truncation, a wrong block size, a corrupted compressed
// block, a foreign layout) is an IoError, never a crash or garbage. The .pvd reader reads back what
// PvdSeries writes, without rewriting it.
#include "io/atomic_file.hpp"
#include "io/pvd_reader.hpp"
#include "io/pvd_series.hpp"
#include "io/vtu_reader.hpp"
#include "io/vtu_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "temp_dir.hpp"

namespace {

using namespace houle;

struct Sample {
  static constexpr std::size_t n = 5;
  std::vector<double> pos2, vel2, rho;
  std::vector<float> f;
  std::vector<std::int32_t> i32;
  std::vector<std::uint32_t> u32;
  Sample() {
    for (std::size_t i = 0; i < n; ++i) {
      pos2.push_back(0.1 * i + 1e-17);
      pos2.push_back(-3.0 / (i + 1));
      vel2.push_back(std::sqrt(2.0) * i);
      vel2.push_back(-1e300 * i);
      rho.push_back(1000.0 + std::nextafter(0.3, 1.0) * i);
      f.push_back(1.0f / 3.0f * static_cast<float>(i));
      i32.push_back(-2147483647 + static_cast<int>(i));
      u32.push_back(4294967295u - static_cast<unsigned>(i));
    }
    rho[2] = std::numeric_limits<double>::quiet_NaN();
  }
  std::vector<VtuField> fields() const {
    return {VtuField::vector("velocity", vel2.data(), 2), VtuField::scalar("density", rho.data()),
            VtuField::scalar("f", f.data()), VtuField::scalar("id", i32.data()),
            VtuField::scalar("u", u32.data())};
  }
};

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

constexpr VtuCompression kBoth[] = {VtuCompression::none, VtuCompression::zlib};

const char* name_of(VtuCompression c) {
  return c == VtuCompression::zlib ? "zlib" : "none";
}

TEST(VtuReader, RoundTripsEveryTypeOfTheWriter2D) {
  for (const VtuCompression c : kBoth) {
    SCOPED_TRACE(name_of(c));
    const Sample s;
    const std::string bytes = format_vtu(Sample::n, 2, s.pos2.data(), s.fields(), 0.125, c);
    const VtuSnapshot r = parse_vtu(bytes, "mem.vtu");
    ASSERT_EQ(r.n, Sample::n);
    EXPECT_EQ(r.time, 0.125);
    ASSERT_EQ(r.points.size(), 3 * Sample::n);
    for (std::size_t i = 0; i < Sample::n; ++i) {
      EXPECT_TRUE(same_bits(r.points[3 * i], s.pos2[2 * i]));
      EXPECT_TRUE(same_bits(r.points[3 * i + 1], s.pos2[2 * i + 1]));
      EXPECT_EQ(r.points[3 * i + 2], 0.0);
    }
    ASSERT_EQ(r.arrays.size(), 5u);
    EXPECT_EQ(r.available, (std::vector<std::string>{"velocity", "density", "f", "id", "u"}));
    const VtuArray* vel = r.find("velocity");
    ASSERT_NE(vel, nullptr);
    EXPECT_EQ(vel->type, "Float64");
    EXPECT_EQ(vel->components, 3);
    for (std::size_t i = 0; i < Sample::n; ++i) {
      EXPECT_TRUE(same_bits(vel->values[3 * i], s.vel2[2 * i]));
      EXPECT_TRUE(same_bits(vel->values[3 * i + 1], s.vel2[2 * i + 1]));
      EXPECT_EQ(vel->values[3 * i + 2], 0.0);
      EXPECT_TRUE(same_bits(r.find("density")->values[i], s.rho[i]));
      EXPECT_EQ(r.find("f")->values[i], static_cast<double>(s.f[i]));
      EXPECT_EQ(r.find("id")->values[i], static_cast<double>(s.i32[i]));
      EXPECT_EQ(r.find("u")->values[i], static_cast<double>(s.u32[i]));
    }
    EXPECT_EQ(r.find("f")->type, "Float32");
    EXPECT_EQ(r.find("id")->type, "Int32");
    EXPECT_EQ(r.find("u")->type, "UInt32");
  }
}

TEST(VtuReader, RoundTrips3DFromDiskAndReadsOnlyWhatIsAsked) {
  test::TempDir dir("houle_vtu_reader_");
  const std::vector<double> pos{1, 2, 3, 4, 5, 6};
  const std::vector<double> p{7, 8};
  const std::vector<double> v{0.5, -0.25, 2.0, 1.0, 1.0, 1.0};
  write_vtu(dir.path() / "a.vtu", 2, 3, pos.data(),
            {VtuField::scalar("pressure", p.data()), VtuField::vector("velocity", v.data(), 3)},
            2.5);
  const VtuSnapshot r = read_vtu(dir.path() / "a.vtu", {"velocity"});
  EXPECT_EQ(r.points, pos);
  EXPECT_EQ(r.time, 2.5);
  ASSERT_EQ(r.arrays.size(), 1u);
  EXPECT_EQ(r.find("pressure"), nullptr);
  EXPECT_EQ(r.find("velocity")->values, v);
  EXPECT_EQ(r.available, (std::vector<std::string>{"pressure", "velocity"}));
}

TEST(VtuReader, ReadsAnEmptySnapshot) {
  for (const VtuCompression c : kBoth) {
    SCOPED_TRACE(name_of(c));
    const std::string bytes = format_vtu(0, 2, nullptr, {}, 1.0, c);
    const VtuSnapshot r = parse_vtu(bytes, "empty.vtu");
    EXPECT_EQ(r.n, 0u);
    EXPECT_TRUE(r.points.empty());
    EXPECT_EQ(r.time, 1.0);
  }
}

// Arrays of several compressed pieces (VTK's 32 KiB): one that ends in a partial piece, one of
// exactly 4096 doubles (its last piece full), come back bit for bit; a file of smooth data is
// smaller compressed; a flipped byte in a compressed piece is an IoError.
TEST(VtuReader, CompressedPiecesRoundTripAndADamagedOneIsAnError) {
  for (const std::size_t n : {std::size_t{10000}, std::size_t{4096}}) {
    std::vector<double> pos(3 * n), p(n);
    for (std::size_t i = 0; i < n; ++i) {
      pos[3 * i] = 0.01 * static_cast<double>(i % 100);
      pos[3 * i + 1] = 0.01 * static_cast<double>(i / 100);
      pos[3 * i + 2] = std::sin(0.001 * static_cast<double>(i));
      p[i] = 1000.0 * 9.81 * pos[3 * i + 1];
    }
    const std::vector<VtuField> fields{VtuField::scalar("pressure", p.data())};
    const std::string zlib = format_vtu(n, 3, pos.data(), fields, 0.75, VtuCompression::zlib);
    const std::string raw = format_vtu(n, 3, pos.data(), fields, 0.75, VtuCompression::none);
    EXPECT_LT(zlib.size(), raw.size());
    EXPECT_NE(zlib.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
    const VtuSnapshot a = parse_vtu(zlib, "z.vtu"), b = parse_vtu(raw, "r.vtu");
    ASSERT_EQ(a.n, n);
    EXPECT_EQ(a.time, 0.75);
    EXPECT_EQ(a.points, pos);
    EXPECT_EQ(a.find("pressure")->values, p);
    EXPECT_EQ(b.points, pos);
    // A byte in the middle of the compressed data (well inside a piece of the points).
    std::string bad = zlib;
    const std::size_t data = bad.find('_', bad.find("<AppendedData")) + 1;
    const std::size_t at = data + (bad.size() - data) / 2;
    bad[at] = static_cast<char>(bad[at] ^ 0x5a);
    EXPECT_THROW(parse_vtu(bad, "bad.vtu"), IoError) << n;
  }
}

// A compressed header that lies: no pieces of zero size, no last piece larger than the others,
// no compressed piece past the end of the file, no more bytes claimed than deflate can make of
// what is there (a huge allocation otherwise), no point count beyond what the file can hold.
TEST(VtuReader, RejectsALyingCompressedHeader) {
  const std::vector<double> pos{0, 0, 1, 1};
  const std::vector<double> p{1, 2};
  const std::string good = format_vtu(2, 2, pos.data(), {VtuField::scalar("pressure", p.data())}, 0,
                                      VtuCompression::zlib);
  ASSERT_NO_THROW(parse_vtu(good, "good.vtu"));
  // TimeValue's block comes first: [1][32768][8][compressed size].
  const std::size_t data = good.find('_', good.find("<AppendedData")) + 1;
  const auto with_word = [&](int k, std::uint64_t v, std::string bad = {}) {
    if (bad.empty()) bad = good;
    std::memcpy(bad.data() + data + 8 * static_cast<std::size_t>(k), &v, sizeof(v));
    return bad;
  };
  EXPECT_THROW(parse_vtu(with_word(1, 0), "x.vtu"), IoError);        // pieces of 0 bytes
  EXPECT_THROW(parse_vtu(with_word(2, 40000), "x.vtu"), IoError);    // last > piece size
  EXPECT_THROW(parse_vtu(with_word(3, 1u << 30), "x.vtu"), IoError); // piece past the end
  EXPECT_THROW(parse_vtu(with_word(0, 1u << 20), "x.vtu"), IoError); // 2^20 pieces
  {
    // 2^40 bytes claimed (2^37 tuples of TimeValue) from a few compressed ones.
    std::string bad = with_word(2, 0, with_word(1, std::uint64_t{1} << 40));
    bad.replace(bad.find("NumberOfTuples=\"1\""), 18, "NumberOfTuples=\"137438953472\"");
    EXPECT_THROW(parse_vtu(bad, "x.vtu"), IoError);
  }
  {
    std::string bad = good;
    bad.replace(bad.find("NumberOfPoints=\"2\""), 18, "NumberOfPoints=\"999999999999\"");
    EXPECT_THROW(parse_vtu(bad, "x.vtu"), IoError);
  }
}

// Every prefix of a file is either an IoError or (cut only in the closing tags after the data)
// the complete snapshot: the reader never reads past the end nor returns partial data.
TEST(VtuReader, EveryTruncationIsAnErrorOrTheWholeSnapshot) {
  for (const VtuCompression c : kBoth) {
    SCOPED_TRACE(name_of(c));
    const Sample s;
    const std::string bytes = format_vtu(Sample::n, 2, s.pos2.data(), s.fields(), 0.5, c);
    const VtuSnapshot full = parse_vtu(bytes, "full.vtu");
    int errors = 0;
    for (std::size_t len = 0; len < bytes.size(); ++len) {
      try {
        const VtuSnapshot r = parse_vtu(std::string_view(bytes).substr(0, len), "cut.vtu");
        EXPECT_EQ(r.points, full.points) << len;
        ASSERT_EQ(r.arrays.size(), full.arrays.size()) << len;
      } catch (const IoError& e) {
        EXPECT_NE(std::string(e.what()).find("cut.vtu"), std::string::npos);
        ++errors;
      }
    }
    EXPECT_GT(errors, static_cast<int>(bytes.size()) - 40); // only the closing tags may go
  }
}

TEST(VtuReader, RejectsAWrongBlockSizeAndForeignLayouts) {
  const std::vector<double> pos{0, 0, 1, 1};
  const std::vector<double> p{1, 2};
  std::string bytes = format_vtu(2, 2, pos.data(), {VtuField::scalar("pressure", p.data())}, 0);
  {
    std::string bad = bytes; // claim 3 points where the blocks hold 2
    bad.replace(bad.find("NumberOfPoints=\"2\""), 18, "NumberOfPoints=\"3\"");
    EXPECT_THROW(parse_vtu(bad, "x.vtu"), IoError);
  }
  {
    std::string bad = bytes;
    bad.replace(bad.find("header_type=\"UInt64\""), 20, "header_type=\"UInt32\"");
    EXPECT_THROW(parse_vtu(bad, "x.vtu"), IoError);
  }
  {
    std::string bad = bytes;
    bad.replace(bad.find("encoding=\"raw\""), 14, "encoding=\"b64\"");
    EXPECT_THROW(parse_vtu(bad, "x.vtu"), IoError);
  }
  {
    std::string bad = bytes; // the first block's size header: a huge byte count
    const std::size_t data = bad.find('_', bad.find("<AppendedData")) + 1;
    for (int k = 0; k < 8; ++k)
      bad[data + static_cast<std::size_t>(k)] = '\xff';
    EXPECT_THROW(parse_vtu(bad, "x.vtu"), IoError);
  }
  EXPECT_THROW(read_vtu("/nonexistent/houle/x.vtu"), IoError);
}

TEST(PvdReader, ReadsWhatPvdSeriesWritesWithoutRewritingIt) {
  test::TempDir dir("houle_pvd_reader_");
  const auto path = dir.path() / "particles.pvd";
  {
    PvdSeries pvd(path);
    pvd.add(0.0, "particles_000000.vtu");
    pvd.add(0.1, "a&b'c.vtu");
    pvd.add(1.0 / 3.0, "particles_000002.vtu");
  }
  const auto before = std::filesystem::last_write_time(path);
  const auto e = read_pvd(path);
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(e[1].file, "a&b'c.vtu");
  EXPECT_EQ(e[2].time, 1.0 / 3.0);
  EXPECT_EQ(std::filesystem::last_write_time(path), before);
  write_file_atomic(dir.path() / "bad.pvd", "<VTKFile type=\"UnstructuredGrid\">\n");
  EXPECT_THROW(read_pvd(dir.path() / "bad.pvd"), IoError);
  write_file_atomic(dir.path() / "bad2.pvd",
                    "<VTKFile type=\"Collection\"><DataSet timestep=\"x\" file=\"a\"/>");
  EXPECT_THROW(read_pvd(dir.path() / "bad2.pvd"), IoError);
}

} // namespace
