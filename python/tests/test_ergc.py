"""Tests of the Python module over shapes built in numpy with known topology.

Run by ctest (test `python_module`), which puts the built module on
PYTHONPATH and the command line tool in ERGC_BINARY.
"""

import json
import os
import pathlib
import runpy
import shutil
import subprocess
import sys
import threading

import numpy as np
import pytest

import ergc

ROOT = pathlib.Path(__file__).resolve().parents[2]
FERTILITY = ROOT / "samples" / "fertility.off"
GOLDEN = ROOT / "tests" / "data"


def torus(around=40, tube=16, major=2.0, minor=0.7, flat=False):
    """A torus of around * tube quads split into triangles. Upright (its axis
    along y, so the height z meets one minimum, two saddles and one maximum),
    or lying flat (axis along z)."""
    # A small phase keeps mirrored vertices off each other's heights.
    u = 2 * np.pi * (np.arange(around) + 0.13) / around
    v = 2 * np.pi * np.arange(tube) / tube
    u, v = np.meshgrid(u, v, indexing="ij")
    ring = major + minor * np.cos(v)
    across, along, height = ring * np.cos(u), minor * np.sin(v), ring * np.sin(u)
    if flat:
        along, height = height, along
    V = np.stack([across, along, height], axis=-1).reshape(-1, 3)
    i, j = np.meshgrid(np.arange(around), np.arange(tube), indexing="ij")
    a = i * tube + j
    b = (i + 1) % around * tube + j
    c = (i + 1) % around * tube + (j + 1) % tube
    d = i * tube + (j + 1) % tube
    F = np.concatenate([np.stack([a, b, c], -1), np.stack([a, c, d], -1)]).reshape(-1, 3)
    return V, F


def sphere(rings=16, segments=24):
    """A UV sphere: two poles and rings - 1 circles of latitude."""
    theta = np.pi * np.arange(1, rings) / rings
    phi = 2 * np.pi * (np.arange(segments) + 0.21) / segments
    theta, phi = np.meshgrid(theta, phi, indexing="ij")
    body = np.stack(
        [np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), np.cos(theta)], -1
    ).reshape(-1, 3)
    V = np.vstack([[0, 0, 1], body, [0, 0, -1]])
    south = len(V) - 1
    s = np.arange(segments)
    t = (s + 1) % segments
    faces = [np.stack([np.zeros(segments, int), 1 + s, 1 + t], -1)]
    for r in range(rings - 2):
        top, bottom = 1 + r * segments, 1 + (r + 1) * segments
        faces.append(np.stack([top + s, bottom + s, bottom + t], -1))
        faces.append(np.stack([top + s, bottom + t, top + t], -1))
    last = 1 + (rings - 2) * segments
    faces.append(np.stack([last + s, np.full(segments, south), last + t], -1))
    return V, np.concatenate(faces)


def replaced(array, index, value):
    """A copy of `array` with one element replaced."""
    copy = array.copy()
    copy[index] = value
    return copy


def node_types(graph):
    return sorted(node["type"] for node in graph["nodes"])


def run_json(*args):
    """The JSON object the command line tool prints for `args` (ctest sets ERGC_BINARY)."""
    out = subprocess.run(
        [os.environ["ERGC_BINARY"], *map(str, args), "--json"],
        check=True, capture_output=True, text=True,
    ).stdout
    return json.loads(out)


def holed_torus():
    """The torus without the two triangles of one quad: one hole of four edges."""
    V, F = torus()
    quad = [0, len(F) // 2]  # (a, b, c) and (a, c, d) of the first quad
    return V, np.delete(F, quad, axis=0)


# --- topology -----------------------------------------------------------------


def test_topology_of_a_torus():
    V, F = torus(around=40, tube=16)
    t = ergc.topology(V, F)
    assert (t["vertices"], t["faces"], t["edges"]) == (640, 1280, 1920)
    assert t["closed"] and t["manifold"] and t["orientable"]
    assert t["components"] == 1 and t["boundary_edges"] == 0 and t["nonmanifold_edges"] == 0
    assert t["euler"] == 0 and t["genus"] == 1 and t["genus_per_component"] == [1]


def test_topology_of_two_components_and_an_open_mesh():
    V, F = torus()
    Vs, Fs = sphere()
    both = ergc.topology(np.vstack([V, Vs + 10]), np.vstack([F, Fs + len(V)]))
    assert both["components"] == 2 and both["genus_per_component"] == [1, 0]
    assert both["genus"] == 1 and both["euler"] == 2
    open_mesh = ergc.topology(V, F[1:])
    assert not open_mesh["closed"] and open_mesh["boundary_edges"] == 3


@pytest.mark.skipif("ERGC_BINARY" not in os.environ, reason="ctest sets ERGC_BINARY")
def test_topology_has_the_values_of_ergc_info_json(tmp_path):
    V, F = torus()
    path = tmp_path / "torus.off"
    ergc.write_mesh(path, V, F)
    cli = json.loads(
        subprocess.run(
            [os.environ["ERGC_BINARY"], "info", str(path), "--json"],
            check=True, capture_output=True, text=True,
        ).stdout
    )
    ours = ergc.topology(V, F)
    for key in ("file", "format", "polygons", "triangulated_polygons", "seconds"):
        del cli[key]
    # JSON has lists where the module has tuples.
    ours["bbox"] = {k: list(v) if isinstance(v, tuple) else v for k, v in ours["bbox"].items()}
    assert ours == cli


# --- Reeb graph ---------------------------------------------------------------


def test_reeb_graph_of_an_upright_torus():
    V, F = torus()
    graph = ergc.reeb_graph(V, F, slices=16)
    assert node_types(graph) == ["max", "min", "saddle", "saddle"]
    stats = graph["stats"]
    assert stats["loops"] == 1 and stats["genus"] == 1 and stats["euler"] == 0
    assert stats["morse_ok"]
    assert stats["nodes"] == {
        "total": 4, "min": 1, "max": 1, "saddle": 2, "degenerate": 0, "handle_like": 0, "macro": 0,
    }
    assert stats["levels"] == len(graph["levels"]) >= 16
    assert np.all(np.diff(graph["levels"]) > 0)
    # The minimum's representative is the lowest vertex, the maximum's the highest.
    by_type = {node["type"]: node for node in graph["nodes"]}
    assert by_type["min"]["representative"].shape == (3,)
    assert by_type["min"]["representative"][2] == V[:, 2].min()
    assert by_type["max"]["representative"][2] == V[:, 2].max()


def test_reeb_graph_arcs_and_contours_are_consistent():
    V, F = torus()
    graph = ergc.reeb_graph(V, F, slices=8)
    nodes, contours = graph["nodes"], graph["contours"]
    for node in nodes:
        assert node["contours"], "every node has a boundary loop"
    for arc in graph["arcs"]:
        lower, upper = nodes[arc["lower"]], nodes[arc["upper"]]
        assert lower["height_max"] <= upper["height_min"]
        assert arc["contours"][0] in lower["contours"]
        assert arc["contours"][-1] in upper["contours"]
    for contour in contours:
        points = contour["points"]
        assert points.dtype == np.float64 and points.ndim == 2 and points.shape[1] == 3
        assert len(points) >= 3
        assert contour["height"] == graph["levels"][contour["level"]]
        np.testing.assert_allclose(points[:, 2], contour["height"], atol=1e-9)


def test_reeb_graph_of_a_sphere():
    V, F = sphere()
    graph = ergc.reeb_graph(V, F)
    assert node_types(graph) == ["max", "min"]
    assert graph["stats"]["loops"] == 0 and graph["stats"]["genus"] == 0


def test_reeb_graph_direction_and_levels():
    V, F = torus()
    # Along its axis the upright torus lies flat: degenerate extrema.
    along_axis = ergc.reeb_graph(V, F, direction="y")
    assert node_types(along_axis) == ["degenerate", "degenerate"]
    assert along_axis["stats"]["loops"] == 1
    same = ergc.reeb_graph(V, F, direction=(0.0, 2.0, 0.0))
    assert node_types(same) == node_types(along_axis)
    assert same["direction"] == (0.0, 1.0, 0.0)
    explicit = ergc.reeb_graph(V, F, levels=[-1.5, -1.0, 0.0, 1.0, 1.5])
    assert explicit["stats"]["slices"] == 5
    assert explicit["stats"]["loops"] == 1
    assert min(explicit["levels"]) < -1.0 and max(explicit["levels"]) > 1.0


# --- encode and decode --------------------------------------------------------


def test_encode_decode_keeps_the_genus_of_a_torus():
    V, F = torus()
    sketch = ergc.encode(V, F)
    assert isinstance(sketch, bytes) and sketch[:4] == b"ERG\x1a"
    assert ergc.encode(V, F) == sketch, "the same mesh gives the same bytes"
    V2, F2, report = ergc.decode(sketch)
    assert V2.dtype == np.float64 and V2.shape[1] == 3
    assert F2.dtype == np.int64 and F2.shape[1] == 3 and F2.min() >= 0 and F2.max() < len(V2)
    assert report["topology_ok"] and report["closed"] and report["manifold"]
    assert report["genus"] == report["original_genus"] == 1
    assert report["components"] == report["original_components"] == 1
    assert (report["vertices"], report["faces"]) == (len(V2), len(F2))
    assert ergc.topology(V2, F2)["genus"] == 1
    assert ergc.decode(bytearray(sketch))[2] == report


@pytest.mark.skipif("ERGC_BINARY" not in os.environ, reason="ctest sets ERGC_BINARY")
def test_encode_and_decode_give_the_bytes_of_the_command_line_tool(tmp_path):
    V, F = torus()
    ergc.write_mesh(tmp_path / "torus.off", V, F)
    tool = os.environ["ERGC_BINARY"]
    for options, settings in (([], {}), (["--bits", "14", "--sections", "2"], dict(bits=14, sections=2))):
        subprocess.run(
            [tool, "encode", tmp_path / "torus.off", "--slices", "20", "--direction", "x", *options,
             "-o", tmp_path / "torus.erg"],
            check=True, capture_output=True,
        )
        sketch = (tmp_path / "torus.erg").read_bytes()
        assert ergc.encode(V, F, slices=20, direction="x", **settings) == sketch
    subprocess.run(
        [tool, "decode", tmp_path / "torus.erg", "-o", tmp_path / "decoded.ply"],
        check=True, capture_output=True,
    )
    V2, F2, _ = ergc.decode(sketch)
    V3, F3 = ergc.read_mesh(tmp_path / "decoded.ply")  # binary double PLY: lossless
    assert np.array_equal(V2, V3) and np.array_equal(F2, F3)


def test_encode_is_error_bounded_by_default():
    V, F = torus()
    sketch = ergc.encode(V, F)
    V2, F2, report = ergc.decode(sketch)
    assert report["genus"] == 1
    assert ergc.compare(V, F, V2, F2)["hausdorff_rel"] <= 0.02
    assert ergc.encode(V, F, max_error=0.02) == sketch
    assert len(ergc.encode(V, F, max_error=0.05)) < len(sketch)
    with pytest.raises(ValueError):
        ergc.encode(V, F, max_error=0.02, slices=12)


def test_encode_settings_change_the_bytes():
    V, F = torus()
    base = ergc.encode(V, F, slices=32)
    assert len(ergc.encode(V, F, slices=32, bits=16)) > len(base)
    assert ergc.encode(V, F, sections=2) != base
    assert ergc.encode(V, F, slices=32, draco=True) != base
    for sketch in (ergc.encode(V, F, draco=True), ergc.encode(V, F, direction="x", slices=12)):
        assert ergc.decode(sketch)[2]["genus"] == 1
    with pytest.raises(ergc.UsageError):
        ergc.encode(V, F, bits=40)


def test_golden_containers_decode_to_their_genus():
    for name, genus in (("torus_v2.erg", 1), ("sphere_v2.erg", 0), ("fertility_v1.erg", 4)):
        _, _, report = ergc.decode((GOLDEN / name).read_bytes())
        assert report["topology_ok"], name
        assert report["genus"] == report["original_genus"] == genus, name


@pytest.mark.skipif("ERGC_BINARY" not in os.environ, reason="ctest sets ERGC_BINARY")
def test_decode_report_has_the_keys_and_values_of_ergc_decode_json(tmp_path):
    V, F = torus()
    sketch = ergc.encode(V, F)
    (tmp_path / "torus.erg").write_bytes(sketch)
    cli = run_json("decode", tmp_path / "torus.erg", "-o", tmp_path / "decoded.ply")
    _, _, report = ergc.decode(sketch)
    del cli["seconds"]
    assert report.pop("topology_message") == ""
    assert report == cli


# --- inspect ------------------------------------------------------------------


def test_inspect_a_sketch():
    V, F = torus()
    sketch = ergc.encode(V, F, slices=20)
    info = ergc.inspect(sketch)
    assert info["bytes"] == len(sketch)
    assert info["genus"] == 1 and info["euler"] == 0 and info["components"] == 1
    assert info["original"]["vertices"] == len(V) and info["original"]["faces"] == len(F)
    assert info["original"]["genus_per_component"] == [1]
    assert info["loops"] == 1 and info["nodes"]["saddle"] == 2
    assert info["nodes"]["total"] == sum(v for k, v in info["nodes"].items() if k != "total")
    assert sum(info["sections"].values()) < info["bytes"]
    assert ergc.inspect(bytearray(sketch)) == info
    assert ergc.inspect(ergc.encode(V, F, draco=True))["draco"] is True


def test_decode_decimates_as_the_command_line_tool_does(tmp_path):
    sketch = (GOLDEN / "fertility_v5.erg").read_bytes()
    _, F, full = ergc.decode(sketch)
    assert len(F) == full["faces"] == full["triangles_before_decimation"]
    _, F2, half = ergc.decode(sketch, decimate=True)
    assert half["triangles_before_decimation"] == full["faces"]
    assert len(F2) == half["faces"] < full["faces"] // 2
    assert half["genus"] == full["original_genus"] == 4
    assert 0 < half["decimation_error"] <= 0.01  # half of the sketch's 2 %
    # `ergc decode` to a GLB decimates by default, to the same surface.
    assert run_json("decode", GOLDEN / "fertility_v5.erg", "-o", tmp_path / "f.glb")["faces"] \
        == half["faces"]
    _, F3, budget = ergc.decode(sketch, triangles=300)
    assert len(F3) <= 300 and budget["genus"] == 4
    _, F4, _ = ergc.decode(sketch, max_error=0)
    assert len(F4) == full["faces"]
    with pytest.raises(ergc.UsageError):
        ergc.decode(sketch, decimate=True, triangles=300)
    with pytest.raises(ergc.UsageError):
        ergc.decode(sketch, max_error=-1)


def test_decode_within_a_byte_budget_reads_whole_chunks():
    # A progressive golden file (format version 4) of a torus, two chunks.
    sketch = (GOLDEN / "torus_v4.erg").read_bytes()
    chunks = ergc.inspect(sketch)["chunks"]
    assert len(chunks) == 2 and chunks[-1]["bytes"] == len(sketch)
    for k, chunk in enumerate(chunks):
        _, F, report = ergc.decode(sketch, max_bytes=chunk["bytes"])
        assert len(F) > 0
        assert report["chunks_used"] == k + 1 and report["bytes_used"] == chunk["bytes"]
        assert report["hausdorff_rel"] == chunk["hausdorff_rel"]
        assert report["genus"] == report["original_genus"] == 1
    with pytest.raises(ergc.UsageError, match="below the"):
        ergc.decode(sketch, max_bytes=chunks[0]["bytes"] - 1)


def test_inspect_refuses_what_decode_refuses():
    V, F = torus()
    sketch = ergc.encode(V, F)
    for data in (b"not a sketch", sketch[: len(sketch) // 2], b""):
        with pytest.raises(ergc.UnreadableInput):
            ergc.inspect(data)
    with pytest.raises(TypeError):
        ergc.inspect("a str is not bytes")


@pytest.mark.skipif("ERGC_BINARY" not in os.environ, reason="ctest sets ERGC_BINARY")
def test_inspect_has_the_values_of_ergc_info_json_on_the_file():
    for name, genus in (("torus_v2.erg", 1), ("fertility_v1.erg", 4)):
        path = GOLDEN / name
        cli = run_json("info", path)
        ours = ergc.inspect(path.read_bytes())
        assert ours["bytes"] == cli["bytes"] == path.stat().st_size, name
        assert ours["genus"] == cli["genus"] == genus, name
        for key in ("file", "format", "seconds"):
            del cli[key]
        assert ours == cli, name


# --- ERGC_sketch ---------------------------------------------------------------


def test_a_glb_carries_the_sketch_and_decodes_it(tmp_path):
    sketch = (GOLDEN / "torus_v4.erg").read_bytes()
    V, F, _ = ergc.decode(sketch)
    for only in (False, True):
        path = tmp_path / ("only.glb" if only else "embed.glb")
        ergc.write_mesh(path, V, F, sketch=sketch, sketch_only=only)
        carried = ergc.embedded_sketch(path.read_bytes())
        assert carried == {"bytes": sketch, "original_genus": 1, "original_components": 1,
                           "sketch_only": only}
        V2, F2, _ = ergc.decode(path.read_bytes())
        assert (V2 == V).all() and (F2 == F).all()
    ergc.write_mesh(tmp_path / "plain.glb", V, F)
    assert ergc.embedded_sketch((tmp_path / "plain.glb").read_bytes()) is None
    with pytest.raises(ergc.UsageError):
        ergc.write_mesh(tmp_path / "x.obj", V, F, sketch=sketch)
    with pytest.raises(ergc.UnreadableInput):
        ergc.write_mesh(tmp_path / "x.glb", V, F, sketch=b"not a sketch")


@pytest.mark.skipif("ERGC_BINARY" not in os.environ, reason="ctest sets ERGC_BINARY")
def test_embedded_sketch_has_the_values_of_ergc_info_json(tmp_path):
    erg = GOLDEN / "torus_v4.erg"
    glb = tmp_path / "torus.glb"
    subprocess.run([os.environ["ERGC_BINARY"], "decode", str(erg), "-o", str(glb),
                    "--embed-sketch"], check=True, capture_output=True)
    cli = run_json("info", glb)["sketch"]
    carried = ergc.embedded_sketch(glb.read_bytes())
    ours = ergc.inspect(carried["bytes"])
    for key in ("original_genus", "original_components", "sketch_only"):
        assert cli.pop(key) == carried[key], key
    assert cli.pop("format_version") == ours["version"]
    assert ours == cli


# --- repair -------------------------------------------------------------------


def test_repair_closes_a_hole():
    V, F = holed_torus()
    assert ergc.topology(V, F)["boundary_loops"] == 1
    V2, F2, report = ergc.repair_mesh(V, F)
    t = ergc.topology(V2, F2)
    assert t["closed"] and t["manifold"] and t["genus"] == 1 and t["boundary_edges"] == 0
    assert report["holes_filled"] == 1 and report["hole_faces_added"] >= 2
    assert len(F2) == len(F) + report["hole_faces_added"]
    assert "filled holes 1" in report["summary"]
    # The result is what the ERG accepts.
    assert ergc.reeb_graph(V2, F2)["stats"]["genus"] == 1


def test_repair_of_a_closed_mesh_changes_nothing_and_a_moebius_band_is_refused():
    V, F = torus()
    V2, F2, report = ergc.repair_mesh(V, F)
    assert report["summary"] == "nothing to repair"
    assert len(V2) == len(V) and len(F2) == len(F)
    # A Moebius band: a strip of quads whose ends are joined with a half twist.
    n = 24
    u = 2 * np.pi * np.arange(n) / n
    V = np.concatenate([
        np.stack([np.cos(u) * (1 + w * np.cos(u / 2)), np.sin(u) * (1 + w * np.cos(u / 2)),
                  w * np.sin(u / 2)], -1)
        for w in (-0.3, 0.3)
    ])
    i = np.arange(n)
    j = (i + 1) % n
    # At the seam the two sides swap: bottom i meets top j and the other way round.
    bottom_j = np.where(j == 0, n + j, j)
    top_j = np.where(j == 0, j, n + j)
    F = np.concatenate([np.stack([i, bottom_j, top_j], -1), np.stack([i, top_j, n + i], -1)])
    assert not ergc.topology(V, F)["orientable"]
    with pytest.raises(ergc.TopologyError):
        ergc.repair_mesh(V, F)


@pytest.mark.skipif("ERGC_BINARY" not in os.environ, reason="ctest sets ERGC_BINARY")
def test_repair_report_has_the_keys_and_values_of_ergc_repair_json(tmp_path):
    V, F = holed_torus()
    ergc.write_mesh(tmp_path / "holed.ply", V, F)
    cli = run_json("repair", tmp_path / "holed.ply", "-o", tmp_path / "closed.ply")
    V2, F2, report = ergc.repair_mesh(V, F)
    assert report.pop("summary")
    topology = cli.pop("topology")
    del cli["seconds"]
    assert report == cli
    V3, F3 = ergc.read_mesh(tmp_path / "closed.ply")
    assert np.array_equal(V2, V3) and np.array_equal(F2, F3)
    assert topology["closed"] and topology["genus"] == 1


# --- write_graph --------------------------------------------------------------


def test_write_graph_writes_each_format(tmp_path):
    V, F = torus()
    graph = ergc.reeb_graph(V, F, slices=16)
    for name in ("torus.json", "torus.dot", "torus.glb"):
        written = ergc.write_graph(tmp_path / name, V, F, slices=16)
        assert written["stats"] == graph["stats"], name
        assert (tmp_path / name).stat().st_size > 0, name
    stored = json.loads((tmp_path / "torus.json").read_text())
    assert stored["stats"]["loops"] == 1 and len(stored["nodes"]) == len(graph["nodes"])
    assert "\ngraph erg {\n" in (tmp_path / "torus.dot").read_text()
    assert (tmp_path / "torus.glb").read_bytes()[:4] == b"glTF"
    with pytest.raises(ergc.UsageError, match="torus.txt"):
        ergc.write_graph(tmp_path / "torus.txt", V, F)
    assert not (tmp_path / "torus.txt").exists()


@pytest.mark.skipif("ERGC_BINARY" not in os.environ, reason="ctest sets ERGC_BINARY")
def test_write_graph_writes_the_file_of_ergc_graph(tmp_path):
    V, F = torus()
    ergc.write_mesh(tmp_path / "torus.ply", V, F)
    subprocess.run(
        [os.environ["ERGC_BINARY"], "graph", tmp_path / "torus.ply", "--slices", "12",
         "--direction", "x", "-o", tmp_path / "cli.json"],
        check=True, capture_output=True,
    )
    ergc.write_graph(tmp_path / "module.json", V, F, slices=12, direction="x")
    assert (tmp_path / "module.json").read_bytes() == (tmp_path / "cli.json").read_bytes()


# --- progress -----------------------------------------------------------------


GRAPH_STAGES = ["checking topology and orientation", "building the Reeb graph"]


def test_progress_names_each_stage():
    V, F = torus()
    stages = []
    sketch = ergc.encode(V, F, progress=stages.append)
    assert stages == GRAPH_STAGES + [
        "choosing the slicing and the sections",
        "measuring each prefix of the chunks",
    ]
    assert sketch == ergc.encode(V, F)
    stages.clear()
    ergc.encode(V, F, slices=32, progress=stages.append)
    assert stages == GRAPH_STAGES + ["choosing, simplifying and coding the sections"]
    stages.clear()
    ergc.decode(sketch, progress=stages.append)
    assert stages == ["reading the sketch", "rebuilding the surface", "checking its topology"]
    stages.clear()
    ergc.reeb_graph(V, F, progress=stages.append)
    assert stages == GRAPH_STAGES
    stages.clear()
    ergc.encode(V, F, progress=None)
    assert stages == []


def test_progress_runs_on_the_calling_thread_with_the_gil(tmp_path):
    V, F = torus()
    seen = []

    def progress(stage):
        # Python objects, allocation and the thread's identity: only with the GIL.
        seen.append((threading.get_ident(), stage, np.arange(3).sum()))

    ergc.write_graph(tmp_path / "torus.json", V, F, progress=progress)
    assert [s for _, s, _ in seen] == GRAPH_STAGES + ["writing " + str(tmp_path / "torus.json")]
    assert {t for t, _, _ in seen} == {threading.get_ident()}
    assert all(total == 3 for _, _, total in seen)


def test_an_exception_in_progress_propagates():
    V, F = torus()
    sketch = ergc.encode(V, F)

    class Stop(Exception):
        pass

    def stop_at(name):
        def progress(stage):
            if stage == name:
                raise Stop(stage)
        return progress

    with pytest.raises(Stop, match="building the Reeb graph"):
        ergc.encode(V, F, progress=stop_at("building the Reeb graph"))
    with pytest.raises(Stop, match="choosing"):
        ergc.encode(V, F, progress=stop_at("choosing the slicing and the sections"))
    with pytest.raises(Stop, match="choosing"):
        ergc.encode(V, F, slices=32,
                    progress=stop_at("choosing, simplifying and coding the sections"))
    with pytest.raises(Stop, match="rebuilding"):
        ergc.decode(sketch, progress=stop_at("rebuilding the surface"))
    def interrupt(stage):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        ergc.reeb_graph(V, F, progress=interrupt)
    # Nothing is left half done: the module works as before.
    assert ergc.encode(V, F) == sketch
    assert ergc.decode(sketch)[2]["genus"] == 1


def test_progress_must_be_callable():
    V, F = torus()
    with pytest.raises(TypeError, match="progress must be callable or None, not int"):
        ergc.encode(V, F, progress=3)


# --- errors -------------------------------------------------------------------


def test_error_classes_mirror_the_exit_codes():
    classes = {
        ergc.InternalError: 1, ergc.UsageError: 2, ergc.UnreadableInput: 3, ergc.TopologyError: 4,
    }
    for cls, code in classes.items():
        assert issubclass(cls, ergc.Error) and cls.exit_code == code
    assert issubclass(ergc.Error, RuntimeError)
    assert issubclass(ergc.UsageError, ValueError)
    assert not issubclass(ergc.TopologyError, ValueError)


def test_an_open_mesh_is_a_topology_error():
    V, F = torus()
    open_F = np.delete(F, 7, axis=0)
    for call in (ergc.reeb_graph, ergc.encode):
        with pytest.raises(ergc.TopologyError) as caught:
            call(V, open_F)
        assert caught.value.exit_code == 4
        assert "boundary" in str(caught.value)


def test_corrupt_bytes_are_unreadable_input():
    V, F = torus()
    sketch = ergc.encode(V, F)
    flipped = bytearray(sketch)
    flipped[len(flipped) // 2] ^= 0x40
    for data in (b"not a sketch", sketch[: len(sketch) // 2], bytes(flipped), b""):
        with pytest.raises(ergc.UnreadableInput) as caught:
            ergc.decode(data)
        assert caught.value.exit_code == 3
    with pytest.raises(TypeError):
        ergc.decode("a str is not bytes")


@pytest.mark.parametrize(
    "vertices, faces, message",
    [
        (lambda V: V[:, :2], lambda F: F, r"V must have shape \(N, 3\), not \(640, 2\)"),
        (lambda V: V.ravel(), lambda F: F, r"V must have shape \(N, 3\), not \(1920,\)"),
        (lambda V: V, lambda F: F[:, [0, 1, 2, 0]], r"F must have shape \(N, 3\)"),
        (lambda V: V, lambda F: F.astype(float), r"F must hold integers, not dtype float64"),
        (lambda V: V.astype(complex), lambda F: F, r"V must hold real numbers"),
        (lambda V: V, lambda F: replaced(F, (7, 2), -1), r"F\[7, 2\] is -1: .*negative"),
        (lambda V: V, lambda F: replaced(F, (9, 1), 640), r"F\[9, 1\] is 640: out of range"),
        (lambda V: replaced(V, (3, 1), np.nan), lambda F: F, r"V\[3, 1\] is nan"),
        (lambda V: replaced(V, (9, 0), -np.inf), lambda F: F, r"V\[9, 0\] is -inf"),
        (lambda V: V * 1e60, lambda F: F, r"V\[\d+, \d\] is .*e\+60: beyond the range"),
        (lambda V: V * 1e-55, lambda F: F, r"V spans only"),
    ],
)
def test_bad_arrays_are_value_errors_naming_the_argument(vertices, faces, message):
    V, F = torus()
    with pytest.raises(ValueError, match=message) as caught:
        ergc.topology(vertices(V), faces(F))
    assert isinstance(caught.value, ergc.UsageError) and caught.value.exit_code == 2


def test_bad_settings_are_value_errors():
    V, F = torus()
    bad = [
        (dict(direction="w"), "direction must be 'x', 'y', 'z' or three numbers"),
        (dict(direction=(1, 0)), "not 2 numbers"),
        (dict(direction=(0, 0, 0)), "must not be zero"),
        (dict(direction=(np.nan, 0, 1)), "finite"),
        (dict(levels=[0.0, np.inf]), r"levels\[1\] is inf"),
        (dict(levels=[]), "at least one height"),
        (dict(slices=0), "slices must be at least 1"),
    ]
    for settings, message in bad:
        with pytest.raises(ValueError, match=message):
            ergc.reeb_graph(V, F, **settings)
    with pytest.raises(ValueError, match=r"V2 must have shape"):
        ergc.compare(V, F, V[:, :2], F)
    with pytest.raises(ValueError, match="samples must not be negative"):
        ergc.compare(V, F, V, F, samples=-1)


def test_any_integer_dtype_and_layout_gives_the_same_result():
    V, F = torus()
    reference = ergc.encode(V, F)
    for faces in (F.astype(np.int32), F.astype(np.uint16), np.asfortranarray(F), F.tolist()):
        assert ergc.encode(V, faces) == reference
    for vertices in (np.asfortranarray(V), V.tolist(), np.hstack([V, V])[:, :3]):
        assert ergc.encode(vertices, F) == reference
    float32 = ergc.topology(V.astype(np.float32), F)
    assert float32["genus"] == 1


# --- files --------------------------------------------------------------------


def test_read_mesh_and_write_mesh_round_trip(tmp_path):
    V, F = ergc.read_mesh(FERTILITY)
    assert V.dtype == np.float64 and V.shape == (4494, 3)
    assert F.dtype == np.int64 and F.shape == (9000, 3)
    assert ergc.topology(V, F)["genus"] == 4
    for name in ("fertility.off", "fertility.ply", "fertility.obj"):
        ergc.write_mesh(tmp_path / name, V, F)
        V2, F2 = ergc.read_mesh(str(tmp_path / name))
        assert np.array_equal(V2, V) and np.array_equal(F2, F), name
    V3, F3 = ergc.read_mesh(tmp_path / "fertility.off")
    assert np.array_equal(V3, V)


def test_file_errors():
    with pytest.raises(ergc.UnreadableInput, match="no_such_mesh.off"):
        ergc.read_mesh("/nonexistent/no_such_mesh.off")
    V, F = torus()
    with pytest.raises(ergc.UsageError, match="unknown"):
        ergc.write_mesh("/tmp/mesh.unknown_extension", V, F)


# --- compare ------------------------------------------------------------------


def test_compare_a_mesh_with_itself_and_with_a_moved_copy():
    V, F = torus()
    same = ergc.compare(V, F, V, F, samples=2000)
    # Zero up to rounding in the point-to-triangle distances.
    assert same["hausdorff_rel"] < 1e-12 and same["mean_rel"] < 1e-12
    assert same["same_topology"] and same["self_intersects"] is False
    assert same["diagonal"] == pytest.approx(ergc.topology(V, F)["bbox"]["diagonal"])
    moved = ergc.compare(V, F, V + [0, 0, 0.1], F, samples=2000)
    # No farther than the translation; about it where the surface is level.
    assert 0.09 < moved["hausdorff"] <= 0.1 + 1e-12
    assert moved["same_topology"]
    sphere_vs_torus = ergc.compare(V, F, *sphere(), samples=2000)
    assert not sphere_vs_torus["same_topology"]
    assert sphere_vs_torus["graph_b"]["loops"] == 0 and sphere_vs_torus["graph_a"]["loops"] == 1


@pytest.mark.skipif("ERGC_BINARY" not in os.environ, reason="ctest sets ERGC_BINARY")
def test_compare_has_the_keys_of_ergc_compare_json(tmp_path):
    V, F = torus()
    V2, F2 = sphere()
    ergc.write_mesh(tmp_path / "a.ply", V, F)  # binary double PLY: lossless
    ergc.write_mesh(tmp_path / "b.ply", V2, F2)
    cli = run_json("compare", tmp_path / "a.ply", tmp_path / "b.ply", "--samples", "500")
    ours = ergc.compare(V, F, V2, F2, samples=500)
    # The module's names for the tool's topology_equal, and why a graph is missing.
    assert set(ours) - {"same_topology", "graph_a_error", "graph_b_error"} == set(cli) - {
        "topology_equal", "seconds"}
    assert ours["same_topology"] == cli["topology_equal"] is False
    for side in ("a", "b"):
        assert set(ours[side]) == set(cli[side])
        assert set(ours["graph_" + side]) == set(cli["graph_" + side])
        assert ours["graph_" + side] == cli["graph_" + side]
    for key in ("hausdorff", "mean", "diagonal", "samples", "self_intersects"):
        assert ours[key] == cli[key], key


# --- threads ------------------------------------------------------------------


def test_encode_releases_the_gil():
    """With forced GIL hand-offs turned off, the main thread can run Python
    while the worker is inside encode only if encode released the GIL."""
    V, F = torus(around=120, tube=48)
    started = threading.Event()
    finished = []

    def work():
        started.set()  # does not drop the GIL
        finished.append(ergc.encode(V, F))

    interval = sys.getswitchinterval()
    sys.setswitchinterval(1000.0)
    try:
        worker = threading.Thread(target=work)
        worker.start()
        started.wait()
        # The first line the main thread runs after the worker set `started`.
        ran_during_encode = not finished
        worker.join()
    finally:
        sys.setswitchinterval(interval)
    assert ran_during_encode
    assert finished[0] == ergc.encode(V, F)


# --- the README example -------------------------------------------------------


def test_readme_example_runs(tmp_path, monkeypatch, capsys):
    (tmp_path / "samples").mkdir()
    shutil.copy(FERTILITY, tmp_path / "samples")
    monkeypatch.chdir(tmp_path)
    runpy.run_path(str(ROOT / "python" / "example.py"), run_name="__main__")
    assert "genus 4" in capsys.readouterr().out
    V, F = ergc.read_mesh(tmp_path / "fertility_sketch.glb")
    assert ergc.topology(V, F)["genus"] == 4


def test_version_is_the_libraries():
    assert ergc.__version__.count(".") == 2
    if "ERGC_BINARY" in os.environ:
        out = subprocess.run(
            [os.environ["ERGC_BINARY"], "--version"], check=True, capture_output=True, text=True
        ).stdout
        assert ergc.__version__ in out
