// Shapes built in code, for exact expectations (pmp-library's tests/helpers.h).
#pragma once

#include <functional>
#include <string>

#include "core/sketch.h"
#include "ergc/mesh.h"
#include "ergc/sketch_info.h"
#include "ergc/status.h"

namespace ergc::test {

//! True in the ASan + UBSan build (ERGC_SANITIZE=ON), where code runs about
//! eight times slower: the corpus decode sweep then decodes one slicing per
//! mesh rather than its full grid, which the Release suite keeps.
#ifdef ERGC_SANITIZED_BUILD
inline constexpr bool kSanitizedBuild = true;
#else
inline constexpr bool kSanitizedBuild = false;
#endif

//! A UV sphere: `rings` latitude bands, `segments` longitudes, poles as single
//! vertices. Closed, genus 0, outward oriented.
Mesh make_sphere(double radius = 1.0, int rings = 24, int segments = 48, Vec3 center = {});

//! A torus around `axis` (unit), major radius R, minor r. Genus 1, outward.
Mesh make_torus(double R = 1.0, double r = 0.35, int major_segments = 64, int minor_segments = 32,
                Vec3 axis = {0, 0, 1}, Vec3 center = {});

//! Two apexes (vertices 0 and 1, at z = +1 and -1) over a ring of n vertices
//! in the plane z = 0: 2n triangles, closed, genus 0, outward; both apexes
//! have valence n.
Mesh make_bipyramid(std::size_t n);

//! An axis-aligned box [lo, hi] with `n` subdivisions per edge; flat faces.
Mesh make_box(Vec3 lo, Vec3 hi, int n = 4);

//! The zero set of `f` over the box [lo, hi] sampled on a grid of cubic cells of
//! side `cell`, by marching tetrahedra. Closed and manifold when f is nonzero on the
//! grid and positive on the box's boundary; oriented towards f > 0 (outward
//! when f < 0 inside).
Mesh make_implicit(const std::function<double(const Vec3&)>& f, Vec3 lo, Vec3 hi, double cell);

//! A chain of `genus` overlapping solid tori lying in the xy-plane: genus `genus`.
Mesh make_genus_chain(int genus, int cells_along_x = 72);

//! A flat plate [0, 2 + 2 holes] x [0, 2] x [0, 0.5] with `holes` square
//! through-holes in a row along x: flat faces, genus `holes`.
Mesh make_plate_with_holes(int holes, double cell = 0.05);

//! Moves every vertex by p -> M p with M a rotation taking z to `axis`.
void rotate_z_to(Mesh& mesh, Vec3 axis);

//! Appends `other` to `mesh` as further components.
void append(Mesh& mesh, const Mesh& other);

//! The bytes of the file at `path`; a test failure, and empty, when it cannot
//! be read.
std::string read_bytes(const std::string& path);

//! Expects `result` to be refused as bad input with one line that names
//! the file ("...`name`: the problem") and, when given, contains `where`.
void expect_bad_input(const Expected<Mesh>& result, const std::string& name,
                      const std::string& where = "");

//! The path of a file in ../shared/meshes, or empty when the corpus is absent.
std::string shared_mesh(const std::string& relative);

//! The sketch of `mesh`'s graph at `slices` along `direction`, with
//! `sections_per_arc` even sections, points as the graph has them (no
//! simplification, no quantization): what the decoder is tested on.
Sketch graph_sketch(const Mesh& mesh, Vec3 direction = {0, 0, 1}, int slices = 32,
                    int sections_per_arc = 0);

//! The container bytes of `sketch` written atomically to `path`.
Status write_sketch(const std::string& path, const Sketch& sketch, bool draco = false);
//! The Sketch in the container at `path`.
Expected<Sketch> read_sketch(const std::string& path, ContainerInfo* info = nullptr);

}  // namespace ergc::test
