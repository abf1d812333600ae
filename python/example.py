# The README's Python example: a mesh to a shape sketch and back, genus kept.
import ergc

V, F = ergc.read_mesh("samples/fertility.off")   # numpy: float64 (N, 3), int64 (M, 3)
print("genus", ergc.topology(V, F)["genus"])      # 4
sketch = ergc.encode(V, F)                        # the .erg bytes, within 2 % of the diagonal
V2, F2, report = ergc.decode(sketch)              # a closed surface again
assert report["genus"] == report["original_genus"] == 4
error = ergc.compare(V, F, V2, F2, samples=20000)["hausdorff_rel"]
print(f"{len(sketch)} bytes, {len(F2)} triangles, Hausdorff {error:.1%} of the diagonal")
ergc.write_mesh("fertility_sketch.glb", V2, F2)
