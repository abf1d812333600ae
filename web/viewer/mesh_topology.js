// The topology of a triangle mesh as the panel shows it: per connected
// component its genus (from Euler's formula, V - E + F = 2 - 2g), for a mesh
// given as positions (xyz per vertex) and indices (3 per triangle). Vertices
// at the same position are one vertex, so a GLB that splits vertices along
// seams (normals, colours per region) measures as the closed surface it is.

// Index of the first vertex at each position.
function weldByPosition(positions) {
  const firstAt = new Map();
  const welded = new Uint32Array(positions.length / 3);
  for (let v = 0; v < welded.length; ++v) {
    const key = `${positions[3 * v]},${positions[3 * v + 1]},${positions[3 * v + 2]}`;
    let first = firstAt.get(key);
    if (first === undefined) {
      first = v;
      firstAt.set(key, v);
    }
    welded[v] = first;
  }
  return welded;
}

function find(parent, v) {
  while (parent[v] !== v) {
    parent[v] = parent[parent[v]];
    v = parent[v];
  }
  return v;
}

// {components, genusPerComponent: [g..], genus (their sum), closed}; the genus
// of a component with a boundary or a non-manifold edge is null.
export function meshTopology(positions, indices) {
  const welded = weldByPosition(positions);
  const vertexCount = welded.length;
  const parent = new Uint32Array(vertexCount).map((_, i) => i);
  const edgeFaces = new Map();  // undirected edge lo * V + hi -> faces on it
  const used = new Uint8Array(vertexCount);
  for (let t = 0; t < indices.length; t += 3) {
    const corners = [welded[indices[t]], welded[indices[t + 1]], welded[indices[t + 2]]];
    for (let i = 0; i < 3; ++i) {
      const a = corners[i];
      const b = corners[(i + 1) % 3];
      used[a] = 1;
      const key = Math.min(a, b) * vertexCount + Math.max(a, b);
      edgeFaces.set(key, (edgeFaces.get(key) ?? 0) + 1);
      const ra = find(parent, a);
      const rb = find(parent, b);
      if (ra !== rb) parent[ra] = rb;
    }
  }
  const componentOf = new Map();  // root -> {v, e, f, closed}
  const component = (v) => {
    const root = find(parent, v);
    let c = componentOf.get(root);
    if (!c) {
      c = { v: 0, e: 0, f: 0, closed: true };
      componentOf.set(root, c);
    }
    return c;
  };
  for (let v = 0; v < vertexCount; ++v) if (used[v]) component(v).v += 1;
  for (const [key, faces] of edgeFaces) {
    const c = component(Math.floor(key / vertexCount));
    c.e += 1;
    if (faces !== 2) c.closed = false;
  }
  for (let t = 0; t < indices.length; t += 3) component(welded[indices[t]]).f += 1;
  const genusPerComponent = [...componentOf.values()].map((c) =>
    c.closed ? (2 - (c.v - c.e + c.f)) / 2 : null,
  );
  const closed = genusPerComponent.every((g) => g !== null);
  return {
    components: genusPerComponent.length,
    genusPerComponent,
    genus: closed ? genusPerComponent.reduce((sum, g) => sum + g, 0) : null,
    closed,
  };
}
