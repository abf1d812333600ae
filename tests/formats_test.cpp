// Mesh file I/O: round trips through every writer and reader, the format
// details each reader must handle, and the untrusted-input promise (every
// malformed file is a one-line kBadInput naming the file and the place).
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/topology.h"
#include "ergc/mesh.h"
#include "ergc/mesh_io.h"
#include "formats/draco_glb.h"
#include "formats/gltf_io.h"
#include "formats/gzip_input.h"
#include "formats/json_nesting.h"
#include "formats/mesh_writers.h"
#include "formats/ply_reader.h"
#include "formats/polygon_triangulation.h"
#include "formats/stl_reader.h"
#include "tests/helpers.h"

namespace ergc::formats {
namespace {

using test::expect_bad_input;
using test::read_bytes;

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------
// Helpers.

class TempDir {
 public:
  TempDir() {
    static int counter = 0;
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string test_name = std::string(info->test_suite_name()) + "_" + info->name();
    for (char& c : test_name) {
      if (c == '/') c = '_';
    }
    path_ = fs::temp_directory_path() / ("ergc_formats_" + std::to_string(::getpid()) + "_" +
                                         test_name + "_" + std::to_string(counter++));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

void write_raw(const std::string& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  ASSERT_TRUE(out.good()) << path;
}

template <typename T>
void put(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

template <typename T>
void put_be(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  for (std::size_t i = sizeof(T); i-- > 0;) out += bytes[i];
}

std::uint32_t crc32(std::string_view data) {
  std::uint32_t crc = 0xffffffffu;
  for (const char c : data) {
    crc ^= static_cast<unsigned char>(c);
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

// A valid gzip member holding `data` in stored (uncompressed) deflate blocks,
// built by hand so the tests need no compressor.
std::string gzip_stored(std::string_view data) {
  std::string out = {'\x1f', '\x8b', '\x08', '\0', '\0', '\0', '\0', '\0', '\0', '\x03'};
  std::size_t at = 0;
  do {
    const std::size_t n = std::min<std::size_t>(data.size() - at, 65535);
    const bool last = at + n == data.size();
    out += static_cast<char>(last ? 1 : 0);
    put<std::uint16_t>(out, static_cast<std::uint16_t>(n));
    put<std::uint16_t>(out, static_cast<std::uint16_t>(~n));
    out.append(data.substr(at, n));
    at += n;
  } while (at < data.size());
  put<std::uint32_t>(out, crc32(data));
  put<std::uint32_t>(out, static_cast<std::uint32_t>(data.size()));
  return out;
}

// A closed octahedron: 6 vertices, 8 outward triangles.
Mesh octahedron() {
  Mesh mesh;
  mesh.positions = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  mesh.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                    {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  return mesh;
}

// A mesh whose coordinates are not exactly representable as floats.
Mesh test_torus() { return test::make_torus(1.0, 0.3125 + 1e-9, 24, 12); }

Expected<Mesh> parse(std::string_view bytes, const std::string& name,
                     MeshReadInfo* info = nullptr) {
  return read_mesh_from_memory(bytes, name, info);
}

// Same triangles in the same order, corner positions equal within `tolerance`
// (relative to the coordinate's magnitude); the vertex numbering may differ.
void expect_same_geometry(const Mesh& expected, const Mesh& actual, double tolerance) {
  ASSERT_EQ(expected.triangle_count(), actual.triangle_count());
  for (std::size_t t = 0; t < expected.triangle_count(); ++t) {
    for (int c = 0; c < 3; ++c) {
      const Vec3& a = expected.positions[expected.triangles[t][static_cast<std::size_t>(c)]];
      const Vec3& b = actual.positions[actual.triangles[t][static_cast<std::size_t>(c)]];
      for (int axis = 0; axis < 3; ++axis) {
        ASSERT_NEAR(a[axis], b[axis], tolerance * std::max(1.0, std::fabs(a[axis])))
            << "triangle " << t << " corner " << c;
      }
    }
  }
}

Vec3 triangle_normal(const Mesh& mesh, std::size_t t) {
  const Triangle& tri = mesh.triangles[t];
  return cross(mesh.positions[tri[1]] - mesh.positions[tri[0]],
               mesh.positions[tri[2]] - mesh.positions[tri[0]]);
}

std::string shared_or_skip(const std::string& relative) { return test::shared_mesh(relative); }

// The bytes of `mesh` in the format of `extension`, as write_mesh writes them.
std::string bytes_of(const Mesh& mesh, const std::string& extension) {
  Expected<std::string> bytes = extension == ".obj"   ? write_obj_bytes(mesh)
                                : extension == ".off" ? write_off_bytes(mesh)
                                : extension == ".ply" ? write_ply_bytes(mesh)
                                : extension == ".stl" ? write_stl_bytes(mesh)
                                                      : write_glb(mesh);
  EXPECT_TRUE(bytes.has_value());
  return bytes.has_value() ? *bytes : std::string();
}

// ---------------------------------------------------------------------------
// Round trips.

class FormatRoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(FormatRoundTrip, WriteThenReadKeepsCountsAndPositions) {
  const std::string extension = GetParam();
  TempDir dir;
  const Mesh mesh = test_torus();
  const std::string path = dir.file("torus" + extension);
  ASSERT_TRUE(write_mesh(mesh, path).is_ok());
  MeshReadInfo info;
  Expected<Mesh> back = read_mesh(path, &info);
  ASSERT_TRUE(back.has_value()) << back.status().message();
  EXPECT_EQ(back->vertex_count(), mesh.vertex_count());
  EXPECT_EQ(back->triangle_count(), mesh.triangle_count());
  EXPECT_TRUE(info.all_triangles());
  const bool lossless = extension == ".obj" || extension == ".off" || extension == ".ply";
  expect_same_geometry(mesh, *back, lossless ? 0.0 : 1e-7);
  if (lossless) {
    EXPECT_EQ(back->positions, mesh.positions);
    EXPECT_EQ(back->triangles, mesh.triangles);
  }
  // No temporary file is left beside the output.
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(dir.path())) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 1u);
}

INSTANTIATE_TEST_SUITE_P(AllWriters, FormatRoundTrip,
                         ::testing::Values(".obj", ".off", ".ply", ".stl", ".glb", ".gltf"),
                         [](const auto& info) { return std::string(info.param + 1); });

TEST(ReadInfo, ReportsFormatNamesAndFaceCounts) {
  const Mesh mesh = octahedron();
  const std::vector<std::pair<std::string, std::string>> expected = {
      {".obj", "OBJ"},
      {".off", "OFF"},
      {".ply", "binary little-endian PLY"},
      {".stl", "binary STL"},
      {".glb", "GLB"}};
  for (const auto& [extension, format] : expected) {
    MeshReadInfo info;
    ASSERT_TRUE(parse(bytes_of(mesh, extension), "m" + extension, &info).has_value());
    EXPECT_EQ(info.format, format);
    EXPECT_EQ(info.polygons, 8u) << extension;
    EXPECT_FALSE(info.compressed);
  }
}

TEST(ReadInfo, UpperCaseExtensionsAreRecognised) {
  const Mesh mesh = octahedron();
  Expected<Mesh> back = parse(bytes_of(mesh, ".stl"), "PART.STL");
  ASSERT_TRUE(back.has_value()) << back.status().message();
  EXPECT_EQ(back->triangle_count(), 8u);
}

// ---------------------------------------------------------------------------
// Writers and atomic files.

TEST(Writers, UnknownOutputExtensionIsAUsageErrorAndWritesNothing) {
  TempDir dir;
  const Status status = write_mesh(octahedron(), dir.file("out.xyz"));
  EXPECT_EQ(status.code(), StatusCode::kUsage);
  EXPECT_NE(status.message().find("out.xyz"), std::string::npos);
  EXPECT_TRUE(fs::is_empty(dir.path()));
  EXPECT_EQ(write_mesh(octahedron(), dir.file("noextension")).code(), StatusCode::kUsage);
  EXPECT_EQ(write_mesh(octahedron(), dir.file("out.obj.gz")).code(), StatusCode::kUsage);
}

TEST(Writers, BinaryStlHeaderDoesNotStartWithSolid) {
  const std::string bytes = bytes_of(octahedron(), ".stl");
  ASSERT_EQ(bytes.size(), 84u + 50u * 8u);
  EXPECT_NE(bytes.substr(0, 5), "solid");
}

TEST(Writers, BrokenMeshIsAnInternalError) {
  Mesh mesh = octahedron();
  mesh.triangles[3][1] = 99;
  for (const char* extension : {".obj", ".off", ".ply", ".stl", ".glb"}) {
    TempDir dir;
    const Status status = write_mesh(mesh, dir.file(std::string("bad") + extension));
    EXPECT_EQ(status.code(), StatusCode::kInternal) << extension;
    EXPECT_TRUE(fs::is_empty(dir.path())) << extension;
  }
}

TEST(AtomicFile, ReplacesExistingFileAndKeepsItsPermissions) {
  TempDir dir;
  const std::string path = dir.file("out.off");
  write_raw(path, "old content");
  fs::permissions(path, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  ASSERT_TRUE(write_mesh(octahedron(), path).is_ok());
  EXPECT_EQ(read_bytes(path).substr(0, 3), "OFF");
  EXPECT_EQ(fs::status(path).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
}

TEST(AtomicFile, FailureLeavesNothingBehind) {
  TempDir dir;
  // The directory does not exist.
  Status status = write_file_atomically(dir.file("missing/out.obj"), "x");
  EXPECT_EQ(status.code(), StatusCode::kUsage);
  EXPECT_NE(status.message().find("missing/out.obj"), std::string::npos);
  // The destination is a directory.
  fs::create_directory(dir.file("sub"));
  status = write_file_atomically(dir.file("sub"), "x");
  EXPECT_EQ(status.code(), StatusCode::kUsage);
  EXPECT_TRUE(fs::is_directory(dir.file("sub")));
  EXPECT_TRUE(fs::is_empty(dir.file("sub")));
  // Only the directory we made is there: no temporary file.
  std::size_t entries = 0;
  for (const auto& entry : fs::directory_iterator(dir.path())) {
    (void)entry;
    ++entries;
  }
  EXPECT_EQ(entries, 1u);
  EXPECT_EQ(write_file_atomically("", "x").code(), StatusCode::kUsage);
}

TEST(AtomicFile, AFullDiskOrFileSizeLimitIsAnUnwritableOutput) {
  // Past the file-size limit a write fails as on a full disk (EFBIG rather
  // than ENOSPC): exit 2 like any unwritable output, not 1, and nothing left.
  TempDir dir;
  const std::string path = dir.file("big.erg");
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{4096, 4096};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    const Status status = write_file_atomically(path, std::string(1 << 20, 'x'));
    const bool as_promised =
        status.code() == StatusCode::kUsage &&
        status.message().find("cannot write the output") != std::string::npos &&
        status.message().find("File too large") != std::string::npos;
    ::_exit(as_promised ? 0 : 1);
  }
  int wait_status = 0;
  ASSERT_EQ(::waitpid(child, &wait_status, 0), child);
  ASSERT_TRUE(WIFEXITED(wait_status));
  EXPECT_EQ(WEXITSTATUS(wait_status), 0);
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

TEST(AtomicFile, WritesExactBytes) {
  TempDir dir;
  std::string bytes(100000, '\0');
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<char>(i * 7);
  ASSERT_TRUE(write_file_atomically(dir.file("blob.bin"), bytes).is_ok());
  EXPECT_EQ(read_bytes(dir.file("blob.bin")), bytes);
}

TEST(AtomicFile, RefusesToOverwriteTheInput) {
  TempDir dir;
  const std::string input = dir.file("in.obj");
  write_raw(input, "v 0 0 0\n");
  const Status status = refuse_to_overwrite_input(input, dir.path().string() + "/./in.obj");
  EXPECT_EQ(status.code(), StatusCode::kUsage);
  EXPECT_TRUE(refuse_to_overwrite_input(input, dir.file("out.obj")).is_ok());
  EXPECT_TRUE(is_same_file(input, input));
  EXPECT_FALSE(is_same_file(input, dir.file("absent.obj")));
}

// ---------------------------------------------------------------------------
// OBJ.

TEST(Obj, CornerFormsNegativeIndicesAndIgnoredStatements) {
  const std::string text =
      "# comment\nmtllib x.mtl\no thing\n"
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0 1.0\n"
      "vt 0 0\nvt 1 0\nvn 0 0 1\ng group\nusemtl m\ns off\n"
      "f 1/1 2/2 3/2\n"
      "f 1//1 3//1 4//1\n"
      "f -4/1/1 -2/2/1 -1/1/1\n"
      "l 1 2\np 3\n";
  MeshReadInfo info;
  Expected<Mesh> mesh = parse(text, "forms.obj", &info);
  ASSERT_TRUE(mesh.has_value()) << mesh.status().message();
  EXPECT_EQ(mesh->vertex_count(), 4u);
  ASSERT_EQ(mesh->triangle_count(), 3u);
  EXPECT_EQ(mesh->triangles[0], (Triangle{0, 1, 2}));
  EXPECT_EQ(mesh->triangles[1], (Triangle{0, 2, 3}));
  EXPECT_EQ(mesh->triangles[2], (Triangle{0, 2, 3}));
  EXPECT_EQ(info.polygons, 3u);
}

TEST(Obj, PolygonsAreTriangulatedWithTheirWinding) {
  // A concave hexagon in the plane z = 0, counter-clockwise, and a concave
  // quad whose reflex corner is corner 1: the diagonal 0-2 would leave it.
  const std::string text =
      "v 0 0 0\nv 4 0 0\nv 4 4 0\nv 2 1 0\nv 0 4 0\nv -1 2 0\n"
      "v 10 0 0\nv 12 1 0\nv 14 0 0\nv 12 4 0\n"
      "f 1 2 3 4 5 6\n"
      "f 7 8 9 10\n";
  MeshReadInfo info;
  Expected<Mesh> mesh = parse(text, "poly.obj", &info);
  ASSERT_TRUE(mesh.has_value()) << mesh.status().message();
  EXPECT_EQ(info.polygons, 2u);
  EXPECT_EQ(info.triangulated_polygons, 2u);
  EXPECT_FALSE(info.all_triangles());
  ASSERT_EQ(mesh->triangle_count(), 4u + 2u);
  double hexagon_area = 0, quad_area = 0;
  for (std::size_t t = 0; t < mesh->triangle_count(); ++t) {
    const Vec3 n = triangle_normal(*mesh, t);
    EXPECT_GT(n.z, 0) << "triangle " << t << " is turned over or degenerate";
    (t < 4 ? hexagon_area : quad_area) += n.z / 2;
  }
  EXPECT_DOUBLE_EQ(hexagon_area, 12.0);  // by the shoelace formula
  EXPECT_DOUBLE_EQ(quad_area, 6.0);
}

TEST(Obj, ForwardReferencesAreAllowed) {
  Expected<Mesh> mesh = parse("f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n", "forward.obj");
  ASSERT_TRUE(mesh.has_value()) << mesh.status().message();
  EXPECT_EQ(mesh->triangle_count(), 1u);
}

TEST(Obj, MalformedFilesAreRejectedWithTheirLine) {
  const std::string v = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  expect_bad_input(parse(v + "f 1 2 4\n", "range.obj"), "range.obj",
                   "face 1 refers to vertex 4 but there are 3 vertices (line 4)");
  expect_bad_input(parse(v + "f 1 2 -4\n", "negative.obj"), "negative.obj", "(line 4)");
  expect_bad_input(parse(v + "f 0 1 2\n", "zero.obj"), "zero.obj", "(line 4)");
  expect_bad_input(parse(v + "f 1 2\n", "two.obj"), "two.obj",
                   "2 corners (at least 3 needed) (line 4)");
  expect_bad_input(parse(v + "f 1 2 x\n", "letter.obj"), "letter.obj", "(line 4)");
  expect_bad_input(parse(v + "f 1 2 3/a\n", "slash.obj"), "slash.obj", "(line 4)");
  expect_bad_input(parse("v 0 0 nan\n" + v + "f 1 2 3\n", "nan.obj"), "nan.obj",
                   "non-finite coordinate (line 1)");
  expect_bad_input(parse(v + "v 1 -inf 0\nf 1 2 3\n", "inf.obj"), "inf.obj", "(line 4)");
  expect_bad_input(parse(v + "v 1e999 0 0\nf 1 2 3\n", "huge.obj"), "huge.obj", "(line 4)");
  expect_bad_input(parse(v + "v 1 2\nf 1 2 3\n", "short.obj"), "short.obj",
                   "fewer than 3 coordinates (line 4)");
  expect_bad_input(parse(v, "nofaces.obj"), "nofaces.obj", "no faces");
  expect_bad_input(parse(v + "f 1 2 99999999999999999999\n", "overflow.obj"), "overflow.obj",
                   "(line 4)");
}

// ---------------------------------------------------------------------------
// OFF.

TEST(Off, VariantsCommentsAndPolygons) {
  const std::string text =
      "COFF # coloured\n"
      "# counts follow\n"
      "5 2 0\n"
      "0 0 0 255 0 0 255\n"
      "1 0 0 255 0 0 255\n"
      "1 1 0 0 255 0 255 # a comment\n"
      "0 1 0 0 0 255 255\n"
      "\n"
      "0.5 0.5 1 0 0 0 255\n"
      "4 0 1 2 3 0.5 0.5 0.5\n"
      "3 0 1 4\n";
  MeshReadInfo info;
  Expected<Mesh> mesh = parse(text, "colours.off", &info);
  ASSERT_TRUE(mesh.has_value()) << mesh.status().message();
  EXPECT_EQ(mesh->vertex_count(), 5u);
  EXPECT_EQ(mesh->triangle_count(), 3u);
  EXPECT_EQ(info.format, "COFF");
  EXPECT_EQ(info.polygons, 2u);
  EXPECT_EQ(info.triangulated_polygons, 1u);

  Expected<Mesh> inline_counts =
      parse("NOFF 3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n", "normals.off");
  ASSERT_TRUE(inline_counts.has_value()) << inline_counts.status().message();
  EXPECT_EQ(inline_counts->triangle_count(), 1u);
}

TEST(Off, MalformedFilesAreRejectedWithTheirLine) {
  const std::string head = "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
  expect_bad_input(parse(head + "3 0 1 2\n3 0 1 0.1\n", "fraction.off"), "fraction.off",
                   "face 1 has a non-integer vertex index '0.1' (line 8)");
  expect_bad_input(parse(head + "3 0 1 2\n3 0 1 9\n", "range.off"), "range.off",
                   "face 1 refers to vertex 9 but there are 4 vertices (line 8)");
  expect_bad_input(parse(head + "3 0 1 2\n3 0 1 -1\n", "negative.off"), "negative.off", "(line 8)");
  expect_bad_input(parse(head + "3 0 1 2\n2 0 1\n", "two.off"), "two.off", "(line 8)");
  expect_bad_input(parse("OFF\n4 2 0\n0 0 0\n1 0 nan\n0 1 0\n0 0 1\n3 0 1 2\n3 0 1 3\n", "nan.off"),
                   "nan.off", "vertex 1 has a non-finite coordinate (line 4)");
  expect_bad_input(parse("OFF\n353535235358 6 0\n0 0 0\n", "claims.off"), "claims.off",
                   "header claims 353535235358 vertices");
  expect_bad_input(parse("OFF\n3 4000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "faces.off"),
                   "faces.off", "(line 2)");
  expect_bad_input(parse("OFF\n-3 1 0\n", "minus.off"), "minus.off", "(line 2)");
  expect_bad_input(parse("PLY\n3 1 0\n", "keyword.off"), "keyword.off", "(line 1)");
  expect_bad_input(parse("4OFF\n1 1 0\n0 0 0 0\n", "fourd.off"), "fourd.off", "(line 1)");
  expect_bad_input(parse("OFF BINARY\n", "binary.off"), "binary.off");
  expect_bad_input(parse("OFF\n3 x 0\n", "counts.off"), "counts.off", "(line 2)");
  expect_bad_input(parse("OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n", "nofaces.off"), "nofaces.off",
                   "no faces");
}

TEST(Off, CorpusFileClaimingBillionsOfVertices) {
  const std::string path = shared_or_skip("bad/OutOfMemory.off");
  if (path.empty()) GTEST_SKIP() << "shared mesh corpus not found";
  expect_bad_input(read_mesh(path), "OutOfMemory.off", "353535235358");
}

// ---------------------------------------------------------------------------
// PLY.

std::string ply_header(const std::string& format, const std::string& elements) {
  return "ply\nformat " + format + " 1.0\ncomment made by formats_test\n" + elements +
         "end_header\n";
}

TEST(Ply, AsciiWithExtraPropertiesAndOtherElements) {
  const std::string text =
      ply_header("ascii",
                 "element vertex 4\nproperty uchar red\nproperty double x\n"
                 "property float y\nproperty int z\nproperty float nx\n"
                 "element edge 2\nproperty list uchar int pair\nproperty int w\n"
                 "element face 2\nproperty int flags\n"
                 "property list uchar uint vertex_index\nproperty uchar red\n"
                 "property list ushort float weights\n") +
      "255 0 0 0 0.5\n0 1 0 0 0.5\n9 0 1 0 0.5\n7 0 0 1 0.5\n"
      "2 0 1 5\n2 1 2 6\n"
      "17 3 0 2 1 200 2 0.5 0.25\n18 4 0 1 2 3 201 0\n";
  MeshReadInfo info;
  Expected<Mesh> mesh = parse(text, "ascii.ply", &info);
  ASSERT_TRUE(mesh.has_value()) << mesh.status().message();
  EXPECT_EQ(info.format, "ascii PLY");
  ASSERT_EQ(mesh->vertex_count(), 4u);
  EXPECT_EQ(mesh->positions[3], (Vec3{0, 0, 1}));
  EXPECT_EQ(mesh->triangle_count(), 3u);
  EXPECT_EQ(mesh->triangles[0], (Triangle{0, 2, 1}));
  EXPECT_EQ(info.polygons, 2u);
  EXPECT_EQ(info.triangulated_polygons, 1u);
}

// A tetrahedron as binary PLY with colour properties after x, y, z and after the
// index list, written in either byte order.
std::string tetrahedron_ply(bool big_endian) {
  std::string bytes = ply_header(big_endian ? "binary_big_endian" : "binary_little_endian",
                                 "element vertex 4\nproperty float x\nproperty float y\n"
                                 "property float z\nproperty uchar red\nproperty double quality\n"
                                 "element face 4\nproperty list uchar int vertex_indices\n"
                                 "property uchar red\nproperty uchar green\nproperty uchar blue\n");
  const float xyz[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (const auto& p : xyz) {
    for (const float c : p) big_endian ? put_be<float>(bytes, c) : put<float>(bytes, c);
    bytes += '\x7f';
    big_endian ? put_be<double>(bytes, 0.5) : put<double>(bytes, 0.5);
  }
  const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  for (const auto& f : faces) {
    bytes += '\3';
    for (const int v : f) big_endian ? put_be<std::int32_t>(bytes, v) : put<std::int32_t>(bytes, v);
    bytes += "\x10\x20\x30";
  }
  return bytes;
}

TEST(Ply, BinaryBothByteOrdersWithExtraFaceProperties) {
  for (const bool big : {false, true}) {
    MeshReadInfo info;
    Expected<Mesh> mesh = parse(tetrahedron_ply(big), "tet.ply", &info);
    ASSERT_TRUE(mesh.has_value()) << mesh.status().message();
    EXPECT_EQ(info.format, big ? "binary big-endian PLY" : "binary little-endian PLY");
    ASSERT_EQ(mesh->vertex_count(), 4u);
    EXPECT_EQ(mesh->positions[1], (Vec3{1, 0, 0}));
    EXPECT_EQ(mesh->positions[3], (Vec3{0, 0, 1}));
    ASSERT_EQ(mesh->triangle_count(), 4u);
    EXPECT_EQ(mesh->triangles[3], (Triangle{1, 2, 3}));
  }
}

TEST(Ply, CorpusFileWithFaceColours) {
  const std::string path = shared_or_skip("good/fixed_top.ply");
  if (path.empty()) GTEST_SKIP() << "shared mesh corpus not found";
  Expected<Mesh> mesh = read_mesh(path);
  ASSERT_TRUE(mesh.has_value()) << mesh.status().message();
  EXPECT_EQ(mesh->vertex_count(), 2374u);
  EXPECT_EQ(mesh->triangle_count(), 4772u);
}

std::string strip_ply(const std::vector<int>& strip) {
  std::string bytes = ply_header("binary_little_endian",
                                 "element vertex 9\nproperty float x\nproperty float y\n"
                                 "property float z\nelement tristrips 1\n"
                                 "property list int int vertex_indices\n");
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) {
      put<float>(bytes, static_cast<float>(col));
      put<float>(bytes, static_cast<float>(row));
      put<float>(bytes, 0.0f);
    }
  }
  put<std::int32_t>(bytes, static_cast<std::int32_t>(strip.size()));
  for (const int v : strip) put<std::int32_t>(bytes, v);
  return bytes;
}

TEST(Ply, TriangleStripsWithRestartsAndStitching) {
  // Two rows of a 3x3 grid: once with a -1 restart, once stitched by repeated
  // indices (four degenerate triangles); the same 8 triangles, one orientation.
  const std::vector<std::vector<int>> strips = {{0, 3, 1, 4, 2, 5, -1, 3, 6, 4, 7, 5, 8},
                                                {0, 3, 1, 4, 2, 5, 5, 3, 3, 6, 4, 7, 5, 8}};
  for (std::size_t s = 0; s < strips.size(); ++s) {
    MeshReadInfo info;
    Expected<Mesh> mesh = parse(strip_ply(strips[s]), "strips.ply", &info);
    ASSERT_TRUE(mesh.has_value()) << mesh.status().message();
    ASSERT_EQ(mesh->triangle_count(), 8u);
    EXPECT_EQ(info.dropped_strip_triangles, s == 0 ? 0u : 4u);
    double area = 0;
    for (std::size_t t = 0; t < mesh->triangle_count(); ++t) {
      const Vec3 n = triangle_normal(*mesh, t);
      EXPECT_LT(n.z, 0) << "strip " << s << " triangle " << t << " has the wrong winding";
      area -= n.z / 2;
    }
    EXPECT_DOUBLE_EQ(area, 4.0);
  }
  expect_bad_input(parse(strip_ply({0, 3, 1, 9}), "strip_range.ply"), "strip_range.ply",
                   "refers to vertex 9 but there are 9 vertices");
}

TEST(Ply, IgeaTriangleStrips) {
  const std::string path = shared_or_skip("good/igea.ply");
  if (path.empty()) GTEST_SKIP() << "shared mesh corpus not found";
  MeshReadInfo info;
  Expected<Mesh> mesh = read_mesh(path, &info);
  ASSERT_TRUE(mesh.has_value()) << mesh.status().message();
  EXPECT_EQ(mesh->vertex_count(), 134345u);
  EXPECT_EQ(mesh->triangle_count(), 268686u);
  EXPECT_EQ(info.polygons, 268686u);
  for (const Triangle& t : mesh->triangles) {
    ASSERT_TRUE(t[0] != t[1] && t[1] != t[2] && t[0] != t[2]);
  }
}

TEST(Ply, MalformedFilesAreRejected) {
  const std::string good = tetrahedron_ply(false);
  // Non-finite vertex: the x of vertex 2 (header, then 2 vertices of 4+4+4+1+8 bytes).
  const std::size_t body = good.find("end_header\n") + 11;
  std::string nan = good;
  const float quiet_nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(&nan[body + 2 * 21], &quiet_nan, 4);
  expect_bad_input(parse(nan, "nan.ply"), "nan.ply", "vertex 2 has a non-finite coordinate (byte");
  // Out-of-range index in face 1.
  std::string range = good;
  const std::int32_t far = 4;
  std::memcpy(&range[body + 4 * 21 + 16 + 1], &far, 4);
  expect_bad_input(parse(range, "range.ply"), "range.ply",
                   "face 1 refers to vertex 4 but there are 4 vertices (byte");
  // A face with two corners.
  std::string two = good;
  two[body + 4 * 21] = '\2';
  expect_bad_input(parse(two, "two.ply"), "two.ply", "face 0 has 2 corners");

  const std::string xyz = "property float x\nproperty float y\nproperty float z\n";
  expect_bad_input(parse(ply_header("binary_little_endian",
                                    "element vertex 4000000000\n" + xyz +
                                        "element face 1\nproperty list uchar int vertex_indices\n"),
                         "billions.ply"),
                   "billions.ply", "header claims 4000000000");
  expect_bad_input(
      parse(ply_header("binary_little_endian", "element vertex 3\n" + xyz +
                                                   "element face 999999999999\n"
                                                   "property list uchar int vertex_indices\n") +
                std::string(36, '\0'),
            "faces.ply"),
      "faces.ply", "header claims 999999999999 face elements");
  expect_bad_input(parse(ply_header("ascii", "element vertex 3\n" + xyz +
                                                 "element face 1\n"
                                                 "property list int int vertex_indices\n") +
                             "0 0 0\n1 0 0\n0 1 0\n2000000000 0 1 2\n",
                         "longlist.ply"),
                   "longlist.ply", "file ends inside face 0 of 1");
  expect_bad_input(parse(ply_header("ascii", "element vertex 3\n" + xyz +
                                                 "element face 1\n"
                                                 "property list uchar int vertex_indices\n") +
                             "0 0 0\n1 0 inf\n0 1 0\n3 0 1 2\n",
                         "inf.ply"),
                   "inf.ply", "vertex 1 has a non-finite coordinate (line");
  expect_bad_input(parse(ply_header("ascii", "element vertex 3\n" + xyz +
                                                 "element face 1\n"
                                                 "property list uchar int vertex_indices\n") +
                             "0 0 0\n1 0 0\n0 1 0\n3 0 1 1.5\n",
                         "fraction.ply"),
                   "fraction.ply", "expected an integer");
  expect_bad_input(parse(ply_header("ascii", "element vertex 3\n" + xyz), "points.ply"),
                   "points.ply", "no face or tristrips element");
  expect_bad_input(parse(ply_header("binary_middle_endian", ""), "format.ply"), "format.ply",
                   "(line 2)");
  expect_bad_input(parse(ply_header("ascii", "element vertex 3\nproperty flot x\n"), "type.ply"),
                   "type.ply", "unknown property type 'flot' (line 5)");
  expect_bad_input(parse("ply\nformat ascii 1.0\nelement vertex 3\n", "noend.ply"), "noend.ply",
                   "end_header");
  expect_bad_input(parse("plx\n", "magic.ply"), "magic.ply", "not a PLY file");
  expect_bad_input(parse(ply_header("ascii",
                                    "element vertex 3\nproperty float x\n"
                                    "element face 1\nproperty list uchar int vertex_indices\n"),
                         "noy.ply"),
                   "noy.ply", "no property y");
}

// ---------------------------------------------------------------------------
// STL.

std::string ascii_stl(const Mesh& mesh, const std::string& name = "thing") {
  std::string text = "solid " + name + "\n";
  for (const Triangle& t : mesh.triangles) {
    text += "  facet normal nan nan nan\n    outer loop\n";
    for (const VertexIndex v : t) {
      const Vec3& p = mesh.positions[v];
      text += "      vertex " + std::to_string(p.x) + " " + std::to_string(p.y) + " " +
              std::to_string(p.z) + "\n";
    }
    text += "    endloop\n  endfacet\n";
  }
  return text + "endsolid " + name + "\n";
}

TEST(Stl, AsciiIsWeldedByExactPosition) {
  MeshReadInfo info;
  Expected<Mesh> mesh = parse(ascii_stl(octahedron()), "octa.stl", &info);
  ASSERT_TRUE(mesh.has_value()) << mesh.status().message();
  EXPECT_EQ(info.format, "ascii STL");
  EXPECT_EQ(mesh->vertex_count(), 6u);
  EXPECT_EQ(mesh->triangle_count(), 8u);
  EXPECT_EQ(info.welded_vertices, 24u - 6u);
  expect_same_geometry(octahedron(), *mesh, 0);
}

TEST(Stl, SeveralSolidsAndUpperCaseKeywords) {
  std::string text = ascii_stl(octahedron(), "a") + ascii_stl(octahedron(), "b");
  text.replace(text.find("facet"), 5, "FACET");
  Expected<Mesh> mesh = parse(text, "two.stl");
  ASSERT_TRUE(mesh.has_value()) << mesh.status().message();
  EXPECT_EQ(mesh->triangle_count(), 16u);
  EXPECT_EQ(mesh->vertex_count(), 6u);
}

TEST(Stl, BinaryWhoseHeaderStartsWithSolid) {
  std::string bytes = bytes_of(octahedron(), ".stl");
  bytes.replace(0, 20, "solid but binary    ");
  EXPECT_TRUE(is_binary_stl(bytes));
  MeshReadInfo info;
  Expected<Mesh> mesh = parse(bytes, "solid.stl", &info);
  ASSERT_TRUE(mesh.has_value()) << mesh.status().message();
  EXPECT_EQ(info.format, "binary STL");
  EXPECT_EQ(mesh->vertex_count(), 6u);
  EXPECT_EQ(info.welded_vertices, 18u);
  // The same file cut short is reported as a truncated binary STL.
  expect_bad_input(parse(bytes.substr(0, bytes.size() - 7), "solid.stl"), "solid.stl",
                   "file ends inside triangle 7 of 8");
}

TEST(Stl, CorpusBinaryFilesWithSolidHeaders) {
  for (const auto& [file, vertices, triangles] : {std::tuple{"good/plate_holes.STL", 618u, 1252u},
                                                  std::tuple{"good/torus.STL", 4350u, 8700u}}) {
    const std::string path = shared_or_skip(file);
    if (path.empty()) GTEST_SKIP() << "shared mesh corpus not found";
    MeshReadInfo info;
    Expected<Mesh> mesh = read_mesh(path, &info);
    ASSERT_TRUE(mesh.has_value()) << mesh.status().message();
    EXPECT_EQ(info.format, "binary STL") << file;
    EXPECT_EQ(mesh->vertex_count(), vertices) << file;
    EXPECT_EQ(mesh->triangle_count(), triangles) << file;
  }
}

TEST(Stl, MalformedFilesAreRejected) {
  std::string four = ascii_stl(octahedron());
  const std::size_t endloop = four.find("    endloop", four.find("facet", 200));
  four.insert(endloop, "      vertex 0 0 0\n");
  expect_bad_input(parse(four, "four.stl"), "four.stl", "has 4 vertices (STL facets have 3) (line");
  std::string two = ascii_stl(octahedron());
  const std::size_t vertex = two.find("      vertex");
  two.erase(vertex, two.find('\n', vertex) + 1 - vertex);
  expect_bad_input(parse(two, "two.stl"), "two.stl", "facet 0 has 2 vertices");
  std::string word = ascii_stl(octahedron());
  word.replace(word.find("vertex 1.000000") + 7, 8, "blah");
  expect_bad_input(parse(word, "word.stl"), "word.stl", "expected a coordinate but found 'blah'");
  std::string nan = ascii_stl(octahedron());
  nan.replace(nan.find("vertex 1.000000") + 7, 8, "nan");
  expect_bad_input(parse(nan, "nan.stl"), "nan.stl", "non-finite coordinate (line");
  const std::string text = ascii_stl(octahedron());
  expect_bad_input(parse(text.substr(0, text.rfind("endsolid")), "noend.stl"), "noend.stl",
                   "endsolid");
  expect_bad_input(parse("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n", "cut.stl"),
                   "cut.stl", "file ends inside facet 0");

  std::string binary = bytes_of(octahedron(), ".stl");
  const float inf = std::numeric_limits<float>::infinity();
  std::memcpy(&binary[84 + 50 * 3 + 12 + 4], &inf, 4);
  expect_bad_input(parse(binary, "inf.stl"), "inf.stl",
                   "triangle 3 has a non-finite coordinate (byte");
  std::string claims = bytes_of(octahedron(), ".stl");
  const std::uint32_t billions = 0xffffffffu;
  std::memcpy(&claims[80], &billions, 4);
  expect_bad_input(parse(claims, "claims.stl"), "claims.stl", "of 4294967295");
  expect_bad_input(parse(std::string(50, 'x'), "short.stl"), "short.stl", "84-byte header");
}

// ---------------------------------------------------------------------------
// glTF and GLB.

std::uint32_t load_le_u32(const std::string& bytes, std::size_t at) {
  std::uint32_t value = 0;
  for (int i = 0; i < 4; ++i) {
    value |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + i])) << (8 * i);
  }
  return value;
}

std::string glb_container(std::string json, std::string bin) {
  while (json.size() % 4 != 0) json += ' ';
  while (bin.size() % 4 != 0) bin += '\0';
  std::string out = "glTF";
  put<std::uint32_t>(out, 2);
  put<std::uint32_t>(
      out, static_cast<std::uint32_t>(12 + 8 + json.size() + (bin.empty() ? 0 : 8 + bin.size())));
  put<std::uint32_t>(out, static_cast<std::uint32_t>(json.size()));
  put<std::uint32_t>(out, 0x4E4F534Au);
  out += json;
  if (!bin.empty()) {
    put<std::uint32_t>(out, static_cast<std::uint32_t>(bin.size()));
    put<std::uint32_t>(out, 0x004E4942u);
    out += bin;
  }
  return out;
}

std::string floats(std::initializer_list<float> values) {
  std::string out;
  for (const float v : values) put<float>(out, v);
  return out;
}

// One triangle (0,0,0) (1,0,0) (0,1,0) with indices, as a buffer and the
// accessors/bufferViews/buffers JSON that describe it.
const std::string kTriangleBin =
    floats({0, 0, 0, 1, 0, 0, 0, 1, 0}) + std::string("\0\0\0\0\1\0\0\0\2\0\0\0", 12);
const std::string kTriangleData =
    R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"},
                   {"bufferView":1,"componentType":5125,"count":3,"type":"SCALAR"}],
       "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},
                      {"buffer":0,"byteOffset":36,"byteLength":12}],
       "buffers":[{"byteLength":48}],
       "meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}])";

std::string triangle_glb(const std::string& scene_json) {
  return glb_container(R"({"asset":{"version":"2.0"},)" + scene_json + "," + kTriangleData + "}",
                       kTriangleBin);
}

TEST(Gltf, NodeTransformsAreComposedDownTheHierarchy) {
  const std::string glb = triangle_glb(
      R"("scene":0,"scenes":[{"nodes":[0]}],
         "nodes":[{"translation":[10,0,0],"children":[1],"mesh":0},
                  {"scale":[2,2,2],"mesh":0,"children":[2]},
                  {"rotation":[0,0,0.70710678118654752,0.70710678118654752],"mesh":0,"children":[3]},
                  {"matrix":[1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,5,1],"mesh":0}])");
  MeshReadInfo info;
  Expected<Mesh> mesh = parse(glb, "nodes.glb", &info);
  ASSERT_TRUE(mesh.has_value()) << mesh.status().message();
  EXPECT_EQ(info.format, "GLB");
  ASSERT_EQ(mesh->triangle_count(), 4u);
  auto corner = [&](std::size_t t, std::size_t c) {
    return mesh->positions[mesh->triangles[t][c]];
  };
  EXPECT_EQ(corner(0, 1), (Vec3{11, 0, 0}));
  EXPECT_EQ(corner(1, 1), (Vec3{12, 0, 0}));
  EXPECT_EQ(corner(1, 2), (Vec3{10, 2, 0}));
  // Rotated a quarter turn about z inside the scale: (1,0,0) -> (0,2,0) + 10x.
  EXPECT_NEAR(corner(2, 1).x, 10, 1e-12);
  EXPECT_NEAR(corner(2, 1).y, 2, 1e-12);
  EXPECT_NEAR(corner(3, 0).z, 10, 1e-12);  // matrix translation 5, scaled by 2
  // (10,0,0) is shared by the first three instances.
  EXPECT_GE(info.welded_vertices, 2u);
  EXPECT_EQ(mesh->vertex_count() + info.welded_vertices, 4u * 3u);
}

TEST(Gltf, MirroringTransformFlipsWinding) {
  Expected<Mesh> mesh = parse(triangle_glb(R"("scenes":[{"nodes":[0]}],
                                             "nodes":[{"scale":[-1,1,1],"mesh":0}])"),
                              "mirror.glb");
  ASSERT_TRUE(mesh.has_value()) << mesh.status().message();
  ASSERT_EQ(mesh->triangle_count(), 1u);
  EXPECT_GT(triangle_normal(*mesh, 0).z, 0);
}

TEST(Gltf, StripsFansNonIndexedAndSkippedLines) {
  // A unit square as a non-indexed strip (4 vertices), the same as a fan with
  // a centre (indexed, ubyte indices), and a LINES primitive to be skipped.
  const std::string bin = floats({0,    0,    0, 1, 0, 0, 0, 1, 0, 1, 1, 0,              // strip
                                  0.5f, 0.5f, 0, 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}) +  // fan
                          std::string("\0\1\2\3\4\1", 6);
  const std::string json =
      R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
    "meshes":[{"primitives":[
      {"attributes":{"POSITION":0},"mode":5},
      {"attributes":{"POSITION":1},"indices":2,"mode":6},
      {"attributes":{"POSITION":0},"mode":1}]}],
    "accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3"},
                 {"bufferView":1,"componentType":5126,"count":5,"type":"VEC3"},
                 {"bufferView":2,"componentType":5121,"count":6,"type":"SCALAR"}],
    "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48},
                   {"buffer":0,"byteOffset":48,"byteLength":60},
                   {"buffer":0,"byteOffset":108,"byteLength":6}],
    "buffers":[{"byteLength":114}]})";
  MeshReadInfo info;
  Expected<Mesh> mesh = parse(glb_container(json, bin), "modes.glb", &info);
  ASSERT_TRUE(mesh.has_value()) << mesh.status().message();
  ASSERT_EQ(mesh->triangle_count(), 2u + 4u);
  double area = 0;
  for (std::size_t t = 0; t < mesh->triangle_count(); ++t) {
    const Vec3 n = triangle_normal(*mesh, t);
    EXPECT_GT(n.z, 0) << "triangle " << t;
    area += n.z / 2;
  }
  EXPECT_DOUBLE_EQ(area, 2.0);
  EXPECT_EQ(mesh->vertex_count(), 5u);  // the square's corners are welded
}

TEST(Gltf, ExternalAndEmbeddedBuffers) {
  TempDir dir;
  write_raw(dir.file("tri.bin"), kTriangleBin);
  std::string json =
      R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)" +
      kTriangleData + "}";
  json.replace(json.find(R"("buffers":[{"byteLength":48}])"), 29,
               R"("buffers":[{"byteLength":48,"uri":"tri.bin"}])");
  write_raw(dir.file("tri.gltf"), json);
  MeshReadInfo info;
  Expected<Mesh> mesh = read_mesh(dir.file("tri.gltf"), &info);
  ASSERT_TRUE(mesh.has_value()) << mesh.status().message();
  EXPECT_EQ(info.format, "glTF");
  EXPECT_EQ(mesh->triangle_count(), 1u);

  // A buffer outside the glTF's directory, by absolute path, is refused.
  TempDir other;
  write_raw(other.file("secret.bin"), kTriangleBin);
  std::string outside = json;
  outside.replace(outside.find("tri.bin"), 7, other.file("secret.bin"));
  write_raw(dir.file("outside.gltf"), outside);
  expect_bad_input(read_mesh(dir.file("outside.gltf")), "outside.gltf");
  // So is one reached through "..".
  fs::create_directory(dir.file("sub"));
  write_raw(dir.file("sub/up.gltf"), json);  // "tri.bin" is not in sub/
  expect_bad_input(read_mesh(dir.file("sub/up.gltf")), "up.gltf");
  std::string up = json;
  up.replace(up.find("tri.bin"), 7, "../tri.bin");
  write_raw(dir.file("sub/up.gltf"), up);
  expect_bad_input(read_mesh(dir.file("sub/up.gltf")), "up.gltf");
  // A missing buffer file.
  std::string missing = json;
  missing.replace(missing.find("tri.bin"), 7, "absent.bin");
  write_raw(dir.file("missing.gltf"), missing);
  expect_bad_input(read_mesh(dir.file("missing.gltf")), "missing.gltf");
  // A link inside the folder that leads out of it, to a file or through a
  // linked folder, is refused: the check is on the real path.
  fs::create_symlink(other.file("secret.bin"), dir.file("link.bin"));
  std::string linked = json;
  linked.replace(linked.find("tri.bin"), 7, "link.bin");
  write_raw(dir.file("linked.gltf"), linked);
  expect_bad_input(read_mesh(dir.file("linked.gltf")), "linked.gltf",
                   "refused: it lies outside the glTF's directory");
  fs::create_directory_symlink(other.path(), dir.file("elsewhere"));
  std::string through = json;
  through.replace(through.find("tri.bin"), 7, "elsewhere/secret.bin");
  write_raw(dir.file("through.gltf"), through);
  expect_bad_input(read_mesh(dir.file("through.gltf")), "through.gltf",
                   "refused: it lies outside the glTF's directory");
  // A link that stays inside the folder is followed.
  fs::create_symlink("tri.bin", dir.file("alias.bin"));
  std::string alias = json;
  alias.replace(alias.find("tri.bin"), 7, "alias.bin");
  write_raw(dir.file("alias.gltf"), alias);
  EXPECT_TRUE(read_mesh(dir.file("alias.gltf")).has_value());

  // Embedded as a data URI by our own writer.
  Expected<std::string> embedded = write_gltf_embedded(octahedron());
  ASSERT_TRUE(embedded.has_value());
  EXPECT_NE(embedded->find("data:application/octet-stream;base64,"), std::string::npos);
  Expected<Mesh> back = parse(*embedded, "embedded.gltf");
  ASSERT_TRUE(back.has_value()) << back.status().message();
  expect_same_geometry(octahedron(), *back, 0);
}

std::string base64(std::string_view data) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < data.size(); i += 3) {
    std::uint32_t bits = static_cast<unsigned char>(data[i]) << 16;
    if (i + 1 < data.size()) bits |= static_cast<unsigned char>(data[i + 1]) << 8;
    if (i + 2 < data.size()) bits |= static_cast<unsigned char>(data[i + 2]);
    out += kAlphabet[bits >> 18 & 63];
    out += kAlphabet[bits >> 12 & 63];
    out += i + 1 < data.size() ? kAlphabet[bits >> 6 & 63] : '=';
    out += i + 2 < data.size() ? kAlphabet[bits & 63] : '=';
  }
  return out;
}

TEST(Gltf, DataUriBuffersWithPaddingAndEscapes) {
  // Buffers of 48, 49 and 50 bytes (no, two and one '=' of padding), with '/'
  // written as the JSON escape "\/" or not, and both data URI media types.
  for (std::size_t extra = 0; extra < 3; ++extra) {
    for (const bool escape : {false, true}) {
      const std::string data = kTriangleBin + std::string(extra, '\xff');
      std::string encoded = base64(data);
      if (escape && encoded.find('/') == std::string::npos) continue;
      if (escape) {
        for (std::size_t at = encoded.find('/'); at != std::string::npos;
             at = encoded.find('/', at + 2)) {
          encoded.replace(at, 1, "\\/");
        }
      }
      const std::string media = extra == 1 ? "application/gltf-buffer" : "application/octet-stream";
      std::string json =
          R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)" +
          kTriangleData + "}";
      json.replace(json.find(R"("buffers":[{"byteLength":48}])"), 29,
                   R"("buffers":[{"byteLength":)" + std::to_string(data.size()) +
                       R"(,"uri":"data:)" + media + ";base64," + encoded + R"("}])");
      Expected<Mesh> mesh = parse(json, "datauri.gltf");
      ASSERT_TRUE(mesh.has_value()) << mesh.status().message() << " extra " << extra;
      EXPECT_EQ(mesh->triangle_count(), 1u);
      EXPECT_EQ(mesh->positions[1], (Vec3{1, 0, 0}));
      // A wrong byteLength is an error, whichever path reads it.
      std::string wrong = json;
      wrong.replace(wrong.find(R"("byteLength":)" + std::to_string(data.size()) + ","),
                    13 + std::to_string(data.size()).size(), R"("byteLength":47)");
      expect_bad_input(parse(wrong, "wrong.gltf"), "wrong.gltf");
    }
  }
}

TEST(Gltf, GlbSceneWithColoursLinesAndPoints) {
  GlbScene scene;
  scene.mesh = octahedron();
  scene.vertex_colors.assign(6, Rgba{0.25f, 0.5f, 0.75f, 1.0f});
  scene.vertex_colors[2] = {2.0f, -1.0f, 0.5f, 1.0f};  // clamped into [0, 1]
  scene.lines.push_back(
      {"arcs", {{0, 0, 0}, {0, 0, 1}, {1, 1, 1}}, {{0, 1}, {1, 2}}, {1, 0, 0, 1}});
  scene.points.push_back({"nodes", {{0, 0, 0}, {1, 1, 1}}, {0, 1, 0, 1}});
  Expected<std::string> glb = write_glb(scene);
  ASSERT_TRUE(glb.has_value()) << glb.status().message();
  ASSERT_EQ(glb->size() % 4, 0u);
  ASSERT_EQ(glb->substr(0, 4), "glTF");

  // The JSON chunk: every accessor's min/max matches its data, views are aligned.
  std::uint32_t json_length = 0;
  std::memcpy(&json_length, glb->data() + 12, 4);
  const nlohmann::json json = nlohmann::json::parse(glb->substr(20, json_length));
  const std::size_t bin_start = 20 + json_length + 8;
  int lines = 0, points = 0, colours = 0;
  for (const auto& mesh : json["meshes"]) {
    for (const auto& primitive : mesh["primitives"]) {
      const int mode = primitive.value("mode", 4);
      lines += mode == 1;
      points += mode == 0;
      colours += primitive["attributes"].contains("COLOR_0");
      const auto& accessor = json["accessors"][primitive["attributes"]["POSITION"].get<int>()];
      const auto& view = json["bufferViews"][accessor["bufferView"].get<int>()];
      const std::size_t offset = view.value("byteOffset", 0);
      EXPECT_EQ(offset % 4, 0u);
      std::array<float, 3> lo{HUGE_VALF, HUGE_VALF, HUGE_VALF},
          hi{-HUGE_VALF, -HUGE_VALF, -HUGE_VALF};
      for (std::size_t i = 0; i < accessor["count"].get<std::size_t>(); ++i) {
        for (std::size_t axis = 0; axis < 3; ++axis) {
          float v = 0;
          std::memcpy(&v, glb->data() + bin_start + offset + 12 * i + 4 * axis, 4);
          lo[axis] = std::min(lo[axis], v);
          hi[axis] = std::max(hi[axis], v);
        }
      }
      for (std::size_t axis = 0; axis < 3; ++axis) {
        EXPECT_EQ(accessor["min"][axis].get<float>(), lo[axis]);
        EXPECT_EQ(accessor["max"][axis].get<float>(), hi[axis]);
      }
    }
  }
  EXPECT_EQ(lines, 1);
  EXPECT_EQ(points, 1);
  EXPECT_EQ(colours, 1);
  EXPECT_EQ(json["asset"]["version"], "2.0");

  // Reading it back keeps only the triangles.
  Expected<Mesh> back = parse(*glb, "scene.glb");
  ASSERT_TRUE(back.has_value()) << back.status().message();
  expect_same_geometry(octahedron(), *back, 0);

  scene.vertex_colors.pop_back();
  EXPECT_EQ(write_glb(scene).status().code(), StatusCode::kInternal);
}

TEST(Gltf, MalformedFilesAreRejected) {
  const std::string scene = R"("scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}])";
  std::string bin = kTriangleBin;
  const std::uint32_t far = 3;
  std::memcpy(&bin[36 + 8], &far, 4);
  expect_bad_input(
      parse(
          glb_container(R"({"asset":{"version":"2.0"},)" + scene + "," + kTriangleData + "}", bin),
          "range.glb"),
      "range.glb", "index 2 refers to vertex 3 but there are 3 vertices");
  bin = kTriangleBin;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(&bin[4], &nan, 4);
  expect_bad_input(
      parse(
          glb_container(R"({"asset":{"version":"2.0"},)" + scene + "," + kTriangleData + "}", bin),
          "nan.glb"),
      "nan.glb", "non-finite position");
  std::string overrun = kTriangleData;
  overrun.replace(overrun.find(R"("count":3,"type":"VEC3")"), 9, R"("count":300000000)");
  expect_bad_input(
      parse(glb_container(R"({"asset":{"version":"2.0"},)" + scene + "," + overrun + "}",
                          kTriangleBin),
            "overrun.glb"),
      "overrun.glb", "overruns");
  expect_bad_input(parse(triangle_glb(R"("scenes":[{"nodes":[0]}],
                                        "nodes":[{"children":[1],"mesh":0},{"children":[0]}])"),
                         "cycle.glb"),
                   "cycle.glb");
  expect_bad_input(parse(triangle_glb(R"("extensionsUsed":["EXT_mesh_gpu_instancing"],
                                        "extensionsRequired":["EXT_mesh_gpu_instancing"],)" +
                                      scene),
                         "instancing.glb"),
                   "instancing.glb",
                   "requires extension EXT_mesh_gpu_instancing, which ergc cannot read");
  // A required meshopt extension with nothing compressed is read as it is.
  EXPECT_TRUE(parse(triangle_glb(R"("extensionsUsed":["EXT_meshopt_compression"],
                                    "extensionsRequired":["EXT_meshopt_compression"],)" +
                                 scene),
                    "meshopt.glb")
                  .has_value());
  expect_bad_input(
      parse(triangle_glb(R"("scenes":[{"nodes":[0]}],"nodes":[{"mesh":7}])"), "mesh.glb"),
      "mesh.glb");
  expect_bad_input(
      parse(triangle_glb(R"("scenes":[{"nodes":[0]}],"nodes":[{"matrix":[1,2,3],"mesh":0}])"),
            "matrix.glb"),
      "matrix.glb");
  expect_bad_input(parse("{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [", "json.gltf"),
                   "json.gltf");
  expect_bad_input(parse("not json at all", "text.gltf"), "text.gltf");
  expect_bad_input(parse(R"({"asset":{"version":"2.0"}})", "nothing.gltf"), "nothing.gltf",
                   "no faces");
  std::string version = triangle_glb(scene);
  version[4] = 1;
  expect_bad_input(parse(version, "version.glb"), "version.glb", "GLB version 1");
}

TEST(Untrusted, CoordinatesOutsideTheDocumentedRangeAreRefused) {
  // Finite but unusable: beyond 1e38 a diagonal or a squared distance
  // overflows (and glTF cannot hold it); below 1e-50 across, areas underflow.
  expect_bad_input(parse("v 0 0 0\nv 1e39 0 0\nv 0 1 0\nf 1 2 3\n", "huge.obj"), "huge.obj",
                   "vertex 1 (counting from 0) has coordinate 1e+39, beyond the range ergc "
                   "accepts (magnitude at most 1e38)");
  expect_bad_input(parse("v 0 0 0\nv 0 0 -1.7e308\nv 0 1 0\nf 1 2 3\n", "max.obj"), "max.obj",
                   "coordinate -1.7e+308");
  EXPECT_TRUE(parse("v 0 0 0\nv 1e38 0 0\nv 0 -1e38 0\nf 1 2 3\n", "edge.obj").has_value());
  expect_bad_input(parse("v 0 0 0\nv 1e-60 0 0\nv 0 1e-60 0\nf 1 2 3\n", "tiny.obj"), "tiny.obj",
                   "the mesh spans only 1e-60");
  // One step of the coordinates' spacing across is a size like any other.
  EXPECT_TRUE(
      parse("v 1 1 1\nv 1 1 1\nv 1 1 1.0000000000000002\nf 1 2 3\n", "ulp.obj").has_value());
  EXPECT_TRUE(parse("v 2 2 2\nv 2 2 2\nv 2 2 2\nf 1 2 3\n", "point.obj").has_value());
  EXPECT_TRUE(parse("v 0 0 0\nv 1e-49 0 0\nv 0 1e-49 0\nf 1 2 3\n", "small.obj").has_value());
  // A glTF whose node matrix scales a unit triangle past the range.
  expect_bad_input(
      parse(triangle_glb(R"("scenes":[{"nodes":[0]}],"nodes":[{"scale":[1e300,1,1],"mesh":0}])"),
            "scaled.glb"),
      "scaled.glb", "beyond the range ergc accepts");
}

TEST(Gltf, DracoCompressedPrimitivesAreDecoded) {
  // ergc could not read its own `decode --draco` output ("accessor[1] invalid
  // bufferView"): KHR_draco_mesh_compression is now decoded through Draco.
  const Mesh mesh = test::make_torus(1.0, 0.35, 24, 12);
  Expected<std::string> glb = write_draco_glb(mesh, 16);
  ASSERT_TRUE(glb.has_value()) << glb.status().message();
  Expected<Mesh> back = parse(*glb, "draco.glb");
  ASSERT_TRUE(back.has_value()) << back.status().message();
  ASSERT_EQ(back->triangle_count(), mesh.triangle_count());
  const TopologyReport topology = measure_topology(*back);
  EXPECT_TRUE(topology.is_closed_orientable_manifold());
  EXPECT_EQ(topology.genus, 1);
  // 16 quantization bits over a 2.7-wide box: within 1e-4 of the original.
  BoundingBox box = back->bounding_box();
  EXPECT_NEAR(box.max.x, mesh.bounding_box().max.x, 1e-4);
  EXPECT_NEAR(box.min.z, mesh.bounding_box().min.z, 1e-4);

  // A corrupt Draco buffer, and counts that disagree with the accessors.
  std::string corrupt = *glb;
  const std::uint32_t json_length = load_le_u32(corrupt, 12);
  const std::size_t bin = 20 + json_length + 8;
  for (std::size_t i = bin + 8; i < corrupt.size(); i += 3) corrupt[i] = static_cast<char>(0x5a);
  expect_bad_input(parse(corrupt, "corrupt.glb"), "corrupt.glb");
  std::string miscounted = *glb;
  const std::size_t count = miscounted.find("\"count\":288");
  ASSERT_NE(count, std::string::npos);
  miscounted.replace(count, 11, "\"count\":289");
  expect_bad_input(parse(miscounted, "miscounted.glb"), "miscounted.glb",
                   "where its accessors declare");
}

TEST(Gltf, DeepJsonNestingIsRefusedBeforeParsing) {
  // 20,000 nested arrays overflowed the stack inside the JSON parser; the
  // bound applies to .gltf, to a GLB's JSON chunk and to .gltf.gz alike.
  const auto nested = [](std::size_t depth) {
    return R"({"asset":{"version":"2.0"},"extras":)" + std::string(depth, '[') +
           std::string(depth, ']') + "}";
  };
  const std::string deep = nested(20000);
  expect_bad_input(parse(deep, "deep.gltf"), "deep.gltf", "JSON nesting deeper than 256 levels");
  expect_bad_input(parse(glb_container(deep, ""), "deep.glb"), "deep.glb",
                   "JSON nesting deeper than 256 levels (byte 311)");
  expect_bad_input(parse(gzip_stored(deep), "deep.gltf.gz"), "deep.gltf.gz", "JSON nesting");
  // Brackets inside strings do not count; nesting up to the bound parses.
  const std::string in_string =
      R"({"asset":{"version":"2.0","generator":")" + std::string(20000, '[') + R"(\"["}})";
  expect_bad_input(parse(in_string, "string.gltf"), "string.gltf", "no faces");
  expect_bad_input(parse(nested(kMaxJsonNesting - 1), "bound.gltf"), "bound.gltf", "no faces");
  expect_bad_input(parse(nested(kMaxJsonNesting), "past.gltf"), "past.gltf", "JSON nesting");
}

// ---------------------------------------------------------------------------
// Every reader: truncation, garbage, empty files, gzip.

TEST(Untrusted, TruncatedFilesAreRejectedAtEveryLength) {
  const Mesh mesh = octahedron();
  // Binary formats: every cut is detectable.
  for (const char* extension : {".ply", ".stl", ".glb"}) {
    const std::string bytes = bytes_of(mesh, extension);
    const std::string name = std::string("cut") + extension;
    for (std::size_t length = 0; length < bytes.size(); ++length) {
      const Expected<Mesh> result = parse(std::string_view(bytes).substr(0, length), name);
      ASSERT_FALSE(result.has_value()) << extension << " cut at " << length;
      expect_bad_input(result, name);
    }
  }
  // Text formats with counts or an end marker: every cut that removes at least
  // one whole number (a cut inside the last number can leave a valid file).
  const std::vector<std::pair<std::string, std::string>> texts = {
      {".off", bytes_of(mesh, ".off")},
      {".ply", ply_header("ascii",
                          "element vertex 6\nproperty float x\nproperty float y\n"
                          "property float z\nelement face 8\n"
                          "property list uchar int vertex_indices\n") +
                   "1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n3 0 2 4\n3 2 1 4\n3 1 3 4\n"
                   "3 3 0 4\n3 2 0 5\n3 1 2 5\n3 3 1 5\n3 0 3 5\n"},
      {".stl", ascii_stl(mesh)}};
  for (const auto& [extension, text] : texts) {
    const std::size_t last_char = text.find_last_not_of(" \n");
    std::size_t limit = text.find_last_of(" \n", last_char) + 1;  // where the last token starts
    if (extension == ".stl") limit = text.rfind("endsolid") + 8;  // its name is optional
    const std::string name = "cut_text" + extension;
    for (std::size_t length = 0; length < limit; ++length) {
      const Expected<Mesh> result = parse(std::string_view(text).substr(0, length), name);
      ASSERT_FALSE(result.has_value()) << extension << " cut at " << length;
      expect_bad_input(result, name);
    }
  }
}

TEST(Untrusted, TruncatedCorpusPlyReportsWhere) {
  const std::string path = shared_or_skip("good/horse.ply");
  if (path.empty()) GTEST_SKIP() << "shared mesh corpus not found";
  Expected<std::string> bytes = read_file_bytes(path);
  ASSERT_TRUE(bytes.has_value());
  const std::size_t header = bytes->find("end_header\n") + 11;
  expect_bad_input(
      parse(std::string_view(*bytes).substr(0, header + 24 * 40000 + 5), "horse.ply"), "horse.ply",
      "file ends inside vertex 40000 of 48485 (byte " + std::to_string(header + 24 * 40000) + ")");
  // Cut to a small fraction, the count itself is refused before any reservation.
  expect_bad_input(parse(std::string_view(*bytes).substr(0, header + 24 * 1000), "horse.ply"),
                   "horse.ply", "header claims 48485 vertex elements");
  expect_bad_input(parse(std::string_view(*bytes).substr(0, bytes->size() - 1), "horse.ply"),
                   "horse.ply", "file ends inside face 96965 of 96966 (byte");
}

TEST(Untrusted, GarbageNeverCrashes) {
  std::mt19937 random(12345);
  for (const char* extension : {".obj", ".off", ".ply", ".stl", ".gltf", ".glb", ".ply.gz"}) {
    for (int trial = 0; trial < 40; ++trial) {
      std::string bytes(1 + random() % 2000, '\0');
      for (char& c : bytes) c = static_cast<char>(random());
      // Half the trials start like a real file of the format.
      if (trial % 2 == 1) {
        const std::string prefix = std::string(extension) == ".ply"   ? "ply\nformat ascii 1.0\n"
                                   : std::string(extension) == ".off" ? "OFF\n3 1 0\n"
                                   : std::string(extension) == ".stl" ? "solid x\n"
                                   : std::string(extension) == ".glb"
                                       ? std::string("glTF\2\0\0\0", 8)
                                       : "v 1 2 3\nf ";
        bytes.replace(0, std::min(prefix.size(), bytes.size()), prefix);
      }
      const std::string name = std::string("garbage") + extension;
      const Expected<Mesh> result = parse(bytes, name);
      if (result.has_value()) continue;  // random OBJ lines may parse
      expect_bad_input(result, name);
    }
  }
}

TEST(Untrusted, FlippedBytesNeverCrash) {
  std::mt19937 random(777);
  const Mesh mesh = test::make_sphere(1.0, 6, 8);
  for (const char* extension : {".obj", ".off", ".ply", ".stl", ".glb"}) {
    const std::string good = bytes_of(mesh, extension);
    for (int trial = 0; trial < 200; ++trial) {
      std::string bytes = good;
      for (int flips = 0; flips < 4; ++flips) {
        bytes[random() % bytes.size()] = static_cast<char>(random());
      }
      const Expected<Mesh> result = parse(bytes, std::string("flipped") + extension);
      if (result.has_value()) {
        for (const Triangle& t : result->triangles) {
          for (const VertexIndex v : t) ASSERT_LT(v, result->vertex_count());
        }
        for (const Vec3& p : result->positions) {
          ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
        }
      } else {
        EXPECT_EQ(result.status().code(), StatusCode::kBadInput) << result.status().message();
      }
    }
  }
}

TEST(Untrusted, EmptyMissingAndUnknownFiles) {
  TempDir dir;
  for (const char* extension : {".obj", ".off", ".ply", ".stl", ".gltf", ".glb"}) {
    const std::string path = dir.file(std::string("empty") + extension);
    write_raw(path, "");
    expect_bad_input(read_mesh(path), path, "empty file");
  }
  expect_bad_input(read_mesh(dir.file("absent.obj")), "absent.obj", "cannot open");
  expect_bad_input(read_mesh(dir.path().string() + "/"), dir.path().string() + "/");
  fs::create_directory(dir.file("folder.obj"));
  expect_bad_input(read_mesh(dir.file("folder.obj")), "folder.obj", "directory");
  write_raw(dir.file("mesh.xyz"), "v 0 0 0\n");
  expect_bad_input(read_mesh(dir.file("mesh.xyz")), "mesh.xyz", "unknown extension '.xyz'");
  expect_bad_input(read_mesh(dir.file("README")), "README", "no file extension");
  // A FIFO with no writer used to block the open forever.
  ASSERT_EQ(::mkfifo(dir.file("fifo.off").c_str(), 0600), 0);
  expect_bad_input(read_mesh(dir.file("fifo.off")), "fifo.off", "is not a regular file (a FIFO)");
  expect_bad_input(read_mesh("/dev/null.off"), "/dev/null.off", "cannot open");
}

TEST(Untrusted, GzipInput) {
  TempDir dir;
  const std::string off = bytes_of(octahedron(), ".off");
  const std::string gz = gzip_stored(off);
  write_raw(dir.file("octa.off.gz"), gz);
  MeshReadInfo info;
  Expected<Mesh> mesh = read_mesh(dir.file("octa.off.gz"), &info);
  ASSERT_TRUE(mesh.has_value()) << mesh.status().message();
  EXPECT_TRUE(info.compressed);
  EXPECT_EQ(info.format, "OFF");
  expect_same_geometry(octahedron(), *mesh, 0);

  // Two members, as `cat a.gz b.gz` makes, are one stream.
  const std::string half = off.substr(0, off.size() / 2);
  Expected<Mesh> joined =
      parse(gzip_stored(half) + gzip_stored(off.substr(half.size())), "joined.OFF.GZ");
  ASSERT_TRUE(joined.has_value()) << joined.status().message();
  EXPECT_EQ(joined->triangle_count(), 8u);

  std::string corrupt = gz;
  corrupt[gz.size() / 2] ^= 0x55;
  expect_bad_input(parse(corrupt, "corrupt.off.gz"), "corrupt.off.gz", "corrupt gzip data");
  for (std::size_t length : {std::size_t{0}, std::size_t{5}, gz.size() / 2, gz.size() - 1}) {
    expect_bad_input(parse(std::string_view(gz).substr(0, length), "short.off.gz"), "short.off.gz");
  }
  expect_bad_input(parse(off, "plain.off.gz"), "plain.off.gz", "not gzip data");
  expect_bad_input(parse(gz + "trailing", "trailing.off.gz"), "trailing.off.gz",
                   "trailing garbage");
  expect_bad_input(parse(gzip_stored(""), "nothing.off.gz"), "nothing.off.gz", "empty file");

  // The output bound: more than max_output bytes is refused, not allocated.
  Expected<std::string> bounded = gunzip(gzip_stored(std::string(10000, 'a')), "bomb.gz", 4096);
  ASSERT_FALSE(bounded.has_value());
  EXPECT_EQ(bounded.status().code(), StatusCode::kBadInput);
  EXPECT_NE(bounded.status().message().find("bomb.gz: gzip data inflates to more than 4096 bytes"),
            std::string::npos);
  EXPECT_TRUE(gunzip(gzip_stored(std::string(4096, 'a')), "fits.gz", 4096).has_value());
}

TEST(Untrusted, GzipKeepsOnlyWhatABinaryPlyHeaderCanUse) {
  // A 4-vertex PLY header before a gigabyte of zeros cost the gigabyte: what
  // the header cannot use is now inflated and checked but not kept.
  const std::string header =
      "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\n"
      "property float y\nproperty float z\nelement face 4\n"
      "property list uchar int vertex_indices\nend_header\n";
  // 4 vertices of 12 bytes, 4 faces of at most 1 + 255 * 4 bytes.
  EXPECT_EQ(ply_binary_extent(header), header.size() + 4 * 12 + 4 * (1 + 255 * 4));
  EXPECT_EQ(ply_binary_extent(header.substr(0, 40)), std::nullopt);  // incomplete
  std::string ascii = header;
  ascii.replace(ascii.find("binary_little_endian"), 20, "ascii");
  EXPECT_EQ(ply_binary_extent(ascii), std::nullopt);
  std::string wide = header;
  wide.replace(wide.find("list uchar"), 10, "list uint");
  EXPECT_EQ(ply_binary_extent(wide), std::nullopt);  // 2^32 entries: no useful bound

  const std::string octahedron_ply = bytes_of(octahedron(), ".ply");
  const std::string padded = octahedron_ply + std::string(std::size_t{8} << 20, '\0');
  const std::string gz = gzip_stored(padded);
  const std::uint64_t extent = *ply_binary_extent(octahedron_ply);
  Expected<std::string> kept = gunzip(gz, "padded.ply.gz", kMaxInflatedBytes, ply_binary_extent);
  ASSERT_TRUE(kept.has_value()) << kept.status().message();
  EXPECT_EQ(kept->size(), std::min<std::uint64_t>(extent, padded.size()));
  EXPECT_EQ(kept->substr(0, octahedron_ply.size()), octahedron_ply);
  Expected<Mesh> mesh = parse(gz, "padded.ply.gz");
  ASSERT_TRUE(mesh.has_value()) << mesh.status().message();
  expect_same_geometry(octahedron(), *mesh, 0);
  // What is not kept is still checked: a corrupt checksum at the end.
  std::string corrupt = gz;
  corrupt[corrupt.size() - 6] ^= 0x40;
  expect_bad_input(parse(corrupt, "crc.ply.gz"), "crc.ply.gz", "corrupt gzip data");
}

// ---------------------------------------------------------------------------
// Triangulation.

TEST(Triangulation, SquareWithAReflexCornerAndADegeneratePolygon) {
  // An L-shaped hexagon: ear clipping must not emit a triangle outside it.
  const std::vector<Vec3> positions = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0},
                                       {1, 1, 0}, {1, 2, 0}, {0, 2, 0}};
  std::vector<Triangle> triangles;
  const std::vector<VertexIndex> corners = {0, 1, 2, 3, 4, 5};
  triangulate_polygon(positions, corners, &triangles);
  ASSERT_EQ(triangles.size(), 4u);
  double area = 0;
  for (const Triangle& t : triangles) {
    const double z = cross(positions[t[1]] - positions[t[0]], positions[t[2]] - positions[t[0]]).z;
    EXPECT_GT(z, 0);
    area += z / 2;
  }
  EXPECT_DOUBLE_EQ(area, 3.0);

  // All corners on one line: no normal; still n - 2 triangles, no crash.
  const std::vector<Vec3> line = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}};
  triangles.clear();
  triangulate_polygon(line, std::vector<VertexIndex>{0, 1, 2, 3, 4}, &triangles);
  EXPECT_EQ(triangles.size(), 3u);
}

TEST(Triangulation, LargeStarPolygonIsTriangulatedInsideItsOutline) {
  // 2,000 corners alternating between two radii: far past ear clipping's
  // bound, and not convex, so a fan would cover the outside of the star.
  const std::size_t n = 2000;
  std::vector<Vec3> positions;
  std::vector<VertexIndex> corners;
  double outline_area = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double angle = 2 * M_PI * static_cast<double>(i) / static_cast<double>(n);
    const double radius = i % 2 == 0 ? 1.0 : 0.5;
    positions.push_back({radius * std::cos(angle), radius * std::sin(angle), 0});
    corners.push_back(static_cast<VertexIndex>(i));
  }
  for (std::size_t i = 0; i < n; ++i) {
    outline_area += cross(positions[i], positions[(i + 1) % n]).z / 2;
  }
  std::vector<Triangle> triangles;
  triangulate_polygon(positions, corners, &triangles);
  ASSERT_EQ(triangles.size(), n - 2);
  double area = 0;
  for (const Triangle& t : triangles) {
    const double z = cross(positions[t[1]] - positions[t[0]], positions[t[2]] - positions[t[0]]).z;
    EXPECT_GT(z, 0);  // the polygon's winding, and no triangle folded over another
    area += z / 2;
  }
  EXPECT_NEAR(area, outline_area, 1e-9 * outline_area);

  // The same star wound the other way round, then tilted out of the plane:
  // the triangles follow the polygon's winding.
  std::vector<VertexIndex> reversed(corners.rbegin(), corners.rend());
  std::vector<Vec3> tilted = positions;
  for (Vec3& p : tilted) p = {p.x, p.y * 0.6, p.y * 0.8};
  triangles.clear();
  triangulate_polygon(tilted, reversed, &triangles);
  ASSERT_EQ(triangles.size(), n - 2);
  for (const Triangle& t : triangles) {
    const Vec3 normal = cross(tilted[t[1]] - tilted[t[0]], tilted[t[2]] - tilted[t[0]]);
    EXPECT_LT(dot(normal, Vec3{0, -0.8, 0.6}), 0);
  }

  // A large polygon that crosses itself still gets n - 2 triangles.
  std::swap(positions[10], positions[500]);
  triangles.clear();
  triangulate_polygon(positions, corners, &triangles);
  EXPECT_EQ(triangles.size(), n - 2);
}

// Inputs the fuzzers found, kept so the fixes stay fixed.
TEST(FuzzRegressions, PlyElementSkippedPastTheEndIsRefused) {
  // A binary PLY whose first (skipped) element claims more bytes than follow:
  // skipping it used to move past the end, and the vertex reader then read
  // out of bounds.
  const std::string path =
      std::string(ERGC_TEST_DATA) + "/fuzz_regressions/ply_skipped_element_overrun.ply";
  const auto mesh = read_mesh(path);
  ASSERT_FALSE(mesh.has_value());
  EXPECT_EQ(mesh.status().code(), StatusCode::kBadInput);
  EXPECT_NE(mesh.status().message().find("file ends inside"), std::string::npos)
      << mesh.status().message();
}

}  // namespace
}  // namespace ergc::formats
