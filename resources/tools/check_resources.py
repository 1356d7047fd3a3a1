#!/usr/bin/env python3
"""Check EvoGrasp's built-in resources (hands and objects, GraspIt! format).

Checks, per file:
  * OFF meshes: parse, closed (after welding identical vertices every
    undirected edge is used by exactly two triangles), consistently oriented
    (every directed edge used once), outward (positive signed volume for every
    connected component), no degenerate triangles.
  * body XML: known material, positive mass / youngs, geometry file exists.
  * robot XML: mandatory DOF children, referenced files exist, link
    dynamicJointType counts match the joints, DOF count == eigengrasp
    dimensions, ORIGIN inside the DOF ranges, virtual contacts reference
    existing chains/links, lie on the link surface with a matching normal.
  * forward kinematics at DOF values 0: links that GraspIt's default
    self-collision rules leave enabled must not intersect; for the Barrett
    the FK test vectors of graspit-notes 1.5 are reproduced.

Prints a per-file report and exits non-zero on any failure.  Stdlib only.
"""

import math
import os
import sys
import xml.etree.ElementTree as ET

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
MATERIALS = {"frictionless", "glass", "metal", "plastic", "wood", "rubber", "stone"}
DOF_MANDATORY = ("defaultVelocity", "maxEffort", "Kp", "Kd", "draggerScale")

failures = []
report_lines = []


def rel(p):
    return os.path.relpath(p, ROOT)


class Report:
    def __init__(self, path):
        self.path = path
        self.errors = []
        self.info = []

    def fail(self, msg):
        self.errors.append(msg)

    def note(self, msg):
        self.info.append(msg)

    def done(self):
        status = "OK  " if not self.errors else "FAIL"
        print("%s %s%s" % (status, rel(self.path), (": " + "; ".join(self.info)) if self.info else ""))
        for e in self.errors:
            print("       ERROR: " + e)
            failures.append("%s: %s" % (rel(self.path), e))


# ---------------------------------------------------------------------------
# vector helpers and rigid transforms (R, t)
# ---------------------------------------------------------------------------

def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def add(a, b):
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


def mul(a, s):
    return (a[0] * s, a[1] * s, a[2] * s)


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def length(a):
    return math.sqrt(dot(a, a))


IDENT = (((1, 0, 0), (0, 1, 0), (0, 0, 1)), (0.0, 0.0, 0.0))


def rmul(a, b):
    return tuple(tuple(sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)) for i in range(3))


def rvec(r, v):
    return tuple(r[i][0] * v[0] + r[i][1] * v[1] + r[i][2] * v[2] for i in range(3))


def compose(a, b):
    """a o b: apply b, then a."""
    return (rmul(a[0], b[0]), add(rvec(a[0], b[1]), a[1]))


def apply(tf, p):
    return add(rvec(tf[0], p), tf[1])


def rot(axis, rad):
    c, s = math.cos(rad), math.sin(rad)
    if axis == "x":
        return (((1, 0, 0), (0, c, -s), (0, s, c)), (0.0, 0.0, 0.0))
    if axis == "y":
        return (((c, 0, s), (0, 1, 0), (-s, 0, c)), (0.0, 0.0, 0.0))
    return (((c, -s, 0), (s, c, 0), (0, 0, 1)), (0.0, 0.0, 0.0))


def trans(v):
    return (IDENT[0], tuple(v))


def dh(theta, d, a, alpha):
    return compose(compose(compose(rot("z", theta), trans((0, 0, d))), trans((a, 0, 0))), rot("x", alpha))


def parse_transform(el):
    tf = IDENT
    for child in el:
        if child.tag == "translation":
            tf = compose(tf, trans(tuple(float(x) for x in child.text.split())))
        elif child.tag == "rotation":
            ang, ax = child.text.split()
            tf = compose(tf, rot(ax.strip(), math.radians(float(ang))))
        elif child.tag == "rotationMatrix":
            m = [float(x) for x in child.text.split()]
            r = tuple(tuple(m[j * 3 + i] for j in range(3)) for i in range(3))  # column-major
            tf = compose(tf, (r, (0.0, 0.0, 0.0)))
        else:
            raise ValueError("unsupported transform element %s" % child.tag)
    return tf


# ---------------------------------------------------------------------------
# meshes
# ---------------------------------------------------------------------------

class Mesh:
    def __init__(self, verts, faces):
        self.verts = verts
        self.faces = faces
        self.normals = []
        for a, b, c in faces:
            n = cross(sub(verts[b], verts[a]), sub(verts[c], verts[a]))
            ln = length(n)
            self.normals.append(mul(n, 1.0 / ln) if ln > 0 else (0.0, 0.0, 0.0))

    def transformed(self, tf):
        return Mesh([apply(tf, v) for v in self.verts], self.faces)

    def bbox(self):
        return [(min(v[i] for v in self.verts), max(v[i] for v in self.verts)) for i in range(3)]


_mesh_cache = {}
_body_cache = {}


def load_off(path):
    tokens = []
    with open(path) as f:
        first = f.readline().strip()
        if first != "OFF":
            raise ValueError("first line is %r, expected OFF" % first)
        for line in f:
            line = line.split("#")[0].strip()
            if line:
                tokens.append(line.split())
    nv, nf, _ = (int(x) for x in tokens[0])
    if len(tokens) != 1 + nv + nf:
        raise ValueError("line count %d does not match header (%d + %d)" % (len(tokens) - 1, nv, nf))
    raw = [tuple(float(x) for x in t) for t in tokens[1:1 + nv]]
    faces_raw = []
    for t in tokens[1 + nv:]:
        if int(t[0]) != 3 or len(t) != 4:
            raise ValueError("non-triangle face %s" % " ".join(t))
        idx = tuple(int(x) for x in t[1:])
        if min(idx) < 0 or max(idx) >= nv:
            raise ValueError("face index out of range")
        faces_raw.append(idx)
    return raw, faces_raw


def check_mesh(path):
    rep = Report(path)
    try:
        raw, faces_raw = load_off(path)
    except Exception as e:  # noqa
        rep.fail("cannot parse: %s" % e)
        rep.done()
        return None
    # weld identical vertices
    weld, verts, remap = {}, [], []
    for v in raw:
        if v not in weld:
            weld[v] = len(verts)
            verts.append(v)
        remap.append(weld[v])
    faces = [tuple(remap[i] for i in f) for f in faces_raw]
    degenerate = 0
    for f in faces:
        a, b, c = (verts[i] for i in f)
        if len(set(f)) < 3 or length(cross(sub(b, a), sub(c, a))) < 1e-6:
            degenerate += 1
    undirected, directed = {}, {}
    for f in faces:
        for i in range(3):
            a, b = f[i], f[(i + 1) % 3]
            undirected[(min(a, b), max(a, b))] = undirected.get((min(a, b), max(a, b)), 0) + 1
            directed[(a, b)] = directed.get((a, b), 0) + 1
    bad_edges = sum(1 for c in undirected.values() if c != 2)
    bad_dir = sum(1 for c in directed.values() if c != 1)
    # connected components (union-find over faces sharing vertices)
    parent = list(range(len(verts)))

    def find(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x
    for a, b, c in faces:
        for u, v in ((a, b), (b, c)):
            ru, rv = find(u), find(v)
            if ru != rv:
                parent[ru] = rv
    comp_vol = {}
    for a, b, c in faces:
        r = find(a)
        comp_vol[r] = comp_vol.get(r, 0.0) + dot(verts[a], cross(verts[b], verts[c])) / 6.0
    vols = sorted(comp_vol.values(), reverse=True)
    bb = Mesh(verts, faces).bbox()
    if len(raw) != len(verts):
        rep.note("welded %d duplicate vertices" % (len(raw) - len(verts)))
    if degenerate:
        rep.fail("%d degenerate triangles" % degenerate)
    if bad_edges:
        rep.fail("%d edges not shared by exactly two triangles (open or non-manifold)" % bad_edges)
    if bad_dir:
        rep.fail("%d directed edges used more than once (inconsistent orientation)" % bad_dir)
    if any(v <= 0 for v in vols):
        rep.fail("component with non-positive signed volume (inward-oriented)")
    rep.note("%d V, %d T, %d component(s), volume %s cm^3, bbox x[%.1f,%.1f] y[%.1f,%.1f] z[%.1f,%.1f]"
             % (len(verts), len(faces), len(vols), "+".join("%.1f" % (v / 1000.0) for v in vols),
                bb[0][0], bb[0][1], bb[1][0], bb[1][1], bb[2][0], bb[2][1]))
    rep.done()
    return Mesh(verts, faces)


def check_body(path):
    """Returns the mesh of the body (or None)."""
    rep = Report(path)
    mesh = None
    try:
        root = ET.parse(path).getroot()
    except Exception as e:  # noqa
        rep.fail("XML parse error: %s" % e)
        rep.done()
        return None
    if root.tag != "root":
        rep.fail("root element is <%s>, expected <root>" % root.tag)
    mat = (root.findtext("material") or "wood").strip()
    if mat not in MATERIALS:
        rep.fail("unknown material %r" % mat)
    mass = root.findtext("mass")
    if mass is not None and float(mass) <= 0:
        rep.fail("mass must be > 0")
    youngs = root.findtext("youngs")
    if youngs is not None and float(youngs) <= 0:
        rep.fail("youngs must be > 0")
    geo = root.find("geometryFile")
    if geo is None:
        rep.fail("no geometryFile")
    else:
        gpath = os.path.join(os.path.dirname(path), geo.text.strip())
        if geo.get("type", "Inventor") != "off":
            rep.fail("geometryFile type is not off")
        if not os.path.isfile(gpath):
            rep.fail("geometry file %s missing" % geo.text)
        else:
            rep.note("material %s%s, mass %s g, geometry %s" % (
                mat, (", youngs %s" % youngs) if youngs else "", mass, geo.text.strip()))
            rep.done()
            key = os.path.normpath(gpath)
            if key not in _mesh_cache:
                _mesh_cache[key] = check_mesh(gpath)
            return _mesh_cache[key]
    rep.done()
    return mesh


# ---------------------------------------------------------------------------
# geometry queries
# ---------------------------------------------------------------------------

def closest_point_triangle(p, a, b, c):
    ab, ac, ap = sub(b, a), sub(c, a), sub(p, a)
    d1, d2 = dot(ab, ap), dot(ac, ap)
    if d1 <= 0 and d2 <= 0:
        return a
    bp = sub(p, b)
    d3, d4 = dot(ab, bp), dot(ac, bp)
    if d3 >= 0 and d4 <= d3:
        return b
    vc = d1 * d4 - d3 * d2
    if vc <= 0 and d1 >= 0 and d3 <= 0:
        return add(a, mul(ab, d1 / (d1 - d3)))
    cp = sub(p, c)
    d5, d6 = dot(ab, cp), dot(ac, cp)
    if d6 >= 0 and d5 <= d6:
        return c
    vb = d5 * d2 - d1 * d6
    if vb <= 0 and d2 >= 0 and d6 <= 0:
        return add(a, mul(ac, d2 / (d2 - d6)))
    va = d3 * d6 - d5 * d4
    if va <= 0 and (d4 - d3) >= 0 and (d5 - d6) >= 0:
        w = (d4 - d3) / ((d4 - d3) + (d5 - d6))
        return add(b, mul(sub(c, b), w))
    denom = 1.0 / (va + vb + vc)
    v, w = vb * denom, vc * denom
    return add(a, add(mul(ab, v), mul(ac, w)))


def nearest_surface(mesh, p):
    best = (1e30, None)
    for fi, (a, b, c) in enumerate(mesh.faces):
        q = closest_point_triangle(p, mesh.verts[a], mesh.verts[b], mesh.verts[c])
        d = length(sub(p, q))
        if d < best[0]:
            best = (d, fi)
    return best


def segment_hits_triangle(p, q, a, b, c):
    e1, e2 = sub(b, a), sub(c, a)
    d = sub(q, p)
    h = cross(d, e2)
    det = dot(e1, h)
    if abs(det) < 1e-12:
        return False
    inv = 1.0 / det
    s = sub(p, a)
    u = inv * dot(s, h)
    if u < 0 or u > 1:
        return False
    qv = cross(s, e1)
    v = inv * dot(d, qv)
    if v < 0 or u + v > 1:
        return False
    t = inv * dot(e2, qv)
    return 0 <= t <= 1


def tri_box(m, fi):
    pts = [m.verts[i] for i in m.faces[fi]]
    return [(min(p[k] for p in pts), max(p[k] for p in pts)) for k in range(3)]


def boxes_overlap(a, b, margin=0.0):
    return all(a[k][0] - margin <= b[k][1] and b[k][0] - margin <= a[k][1] for k in range(3))


def point_inside(mesh, p):
    # ray along a slightly skewed direction; parity of crossings
    q = add(p, (1e4, 1.234, 2.345))
    hits = 0
    for a, b, c in mesh.faces:
        if segment_hits_triangle(p, q, mesh.verts[a], mesh.verts[b], mesh.verts[c]):
            hits += 1
    return hits % 2 == 1


def meshes_intersect(m1, m2):
    """Returns (intersect?, approx. minimum vertex gap or None)."""
    b1, b2 = m1.bbox(), m2.bbox()
    if not boxes_overlap(b1, b2, 0.0):
        return False, None
    ov = [(max(b1[k][0], b2[k][0]), min(b1[k][1], b2[k][1])) for k in range(3)]
    for (ma, mb) in ((m1, m2), (m2, m1)):
        tris_b = [fi for fi in range(len(mb.faces)) if boxes_overlap(tri_box(mb, fi), ov)]
        tb = [(tri_box(mb, fi), fi) for fi in tris_b]
        edges = set()
        for f in ma.faces:
            for i in range(3):
                e = (min(f[i], f[(i + 1) % 3]), max(f[i], f[(i + 1) % 3]))
                edges.add(e)
        for (i, j) in edges:
            p, q = ma.verts[i], ma.verts[j]
            eb = [(min(p[k], q[k]), max(p[k], q[k])) for k in range(3)]
            if not boxes_overlap(eb, ov):
                continue
            for box, fi in tb:
                if boxes_overlap(eb, box):
                    a, b, c = (mb.verts[x] for x in mb.faces[fi])
                    if segment_hits_triangle(p, q, a, b, c):
                        return True, 0.0
    if point_inside(m2, m1.verts[0]) or point_inside(m1, m2.verts[0]):
        return True, 0.0
    return False, None


# ---------------------------------------------------------------------------
# robots
# ---------------------------------------------------------------------------

def parse_dof_expr(expr):
    """GraspIt DOF expression 'dN[*ratio][+offset]' -> (dof, ratio, offset_deg)."""
    s = expr.strip()
    if not s.startswith("d"):
        return None, 1.0, float(s)
    s = s[1:]
    i = 0
    while i < len(s) and s[i].isdigit():
        i += 1
    dof = int(s[:i])
    rest = s[i:]
    ratio, offset = 1.0, 0.0
    if rest.startswith("*"):
        j = 1
        while j < len(rest) and (rest[j].isdigit() or rest[j] in ".-"):
            j += 1
        ratio = float(rest[1:j])
        rest = rest[j:]
    if rest.startswith("+"):
        offset = float(rest[1:])
    elif rest:
        raise ValueError("unparsed DOF expression tail %r in %r" % (rest, expr))
    return dof, ratio, offset


class Robot:
    pass


def load_robot(path, rep):
    robot = Robot()
    root = ET.parse(path).getroot()
    base = os.path.dirname(path)
    robot.type, robot.name = root.get("type"), root.get("DBName", root.get("type"))
    robot.dofs = []
    for i, d in enumerate(root.findall("dof")):
        for tag in DOF_MANDATORY:
            if d.find(tag) is None:
                rep.fail("dof %d lacks mandatory <%s>" % (i, tag))
        robot.dofs.append({"type": d.get("type"),
                           "vel": float(d.findtext("defaultVelocity", "0")),
                           "lo": -1e9, "hi": 1e9})
    palm_file = os.path.join(base, "iv", root.findtext("palm").strip())
    if not os.path.isfile(palm_file):
        rep.fail("palm file missing: %s" % rel(palm_file))
    robot.palm = palm_file
    robot.chains = []
    for ci, ch in enumerate(root.findall("chain")):
        tel = ch.find("transform")
        chain = {"base": parse_transform(tel) if tel is not None else IDENT, "joints": [], "links": []}
        for j in ch.findall("joint"):
            if j.get("type") != "Revolute":
                rep.fail("chain %d: only revolute joints are checked" % ci)
                continue
            dof, ratio, off = parse_dof_expr(j.findtext("theta"))
            jt = {"dof": dof, "ratio": ratio, "offset": math.radians(off),
                  "d": float(j.findtext("d")), "a": float(j.findtext("a")),
                  "alpha": math.radians(float(j.findtext("alpha"))),
                  "lo": math.radians(float(j.findtext("minValue"))),
                  "hi": math.radians(float(j.findtext("maxValue")))}
            if dof is None or dof >= len(robot.dofs):
                rep.fail("chain %d: joint references missing DOF %s" % (ci, dof))
            else:
                D = robot.dofs[dof]
                lo, hi = sorted((jt["lo"] / ratio, jt["hi"] / ratio))
                D["lo"], D["hi"] = max(D["lo"], lo), min(D["hi"], hi)
            chain["joints"].append(jt)
        njoint = 0
        for l in ch.findall("link"):
            kind = l.get("dynamicJointType")
            count = {"Revolute": 1, "Prismatic": 1, "Universal": 2, "Ball": 3}.get(kind)
            if count is None:
                rep.fail("chain %d: unsupported dynamicJointType %r" % (ci, kind))
                count = 1
            njoint += count
            lf = os.path.join(base, "iv", l.text.strip())
            if not os.path.isfile(lf):
                rep.fail("link file missing: %s" % rel(lf))
            chain["links"].append((lf, njoint - 1))
        if njoint != len(chain["joints"]):
            rep.fail("chain %d: links account for %d joints, chain has %d" % (ci, njoint, len(chain["joints"])))
        robot.chains.append(chain)
    robot.eigen = root.findtext("eigenGrasps")
    robot.virtual = root.findtext("virtualContacts")
    robot.eigen = os.path.join(base, robot.eigen.strip()) if robot.eigen else None
    robot.virtual = os.path.join(base, robot.virtual.strip()) if robot.virtual else None
    ad = root.find("approachDirection")
    robot.approach = None
    if ad is not None:
        robot.approach = (tuple(float(x) for x in ad.findtext("referenceLocation").split()),
                          tuple(float(x) for x in ad.findtext("direction").split()))
    return robot


def link_poses(robot, q):
    """World pose of every link (chain, link) for DOF vector q (hand at identity)."""
    poses = {}
    for ci, ch in enumerate(robot.chains):
        frames = []
        tf = ch["base"]
        for jt in ch["joints"]:
            theta = jt["ratio"] * q[jt["dof"]] + jt["offset"]
            tf = compose(tf, dh(theta, jt["d"], jt["a"], jt["alpha"]))
            frames.append(tf)
        for li, (lf, last) in enumerate(ch["links"]):
            poses[(ci, li)] = frames[last]
    return poses, None


def check_eigen(robot, rep):
    path = robot.eigen
    erep = Report(path)
    D = len(robot.dofs)
    root = ET.parse(path).getroot()
    dims = int(root.get("dimensions"))
    if dims != D:
        erep.fail("dimensions=%d but the robot has %d DOFs" % (dims, D))
    egs = root.findall("EG")
    if not egs:
        erep.fail("no <EG>")
    vecs = []
    for i, eg in enumerate(egs):
        dv = eg.find("DimVals")
        vec = [0.0] * dims
        for k, v in dv.attrib.items():
            idx = int(k[1:])
            if not k.startswith("d") or idx >= dims:
                erep.fail("EG %d: attribute %s outside dimensions" % (i, k))
                continue
            vec[idx] = float(v)
        n = math.sqrt(sum(x * x for x in vec))
        if n == 0:
            erep.fail("EG %d is zero" % i)
        elif abs(n - 1.0) > 1e-4:
            erep.note("EG %d norm %.4f (normalised on load)" % (i, n))
        vecs.append(vec)
    for i in range(len(vecs)):
        for j in range(i):
            c = abs(sum(a * b for a, b in zip(vecs[i], vecs[j])))
            if c > 0.999:
                erep.fail("EG %d and EG %d are parallel" % (j, i))
    org = root.find("ORIGIN")
    if org is None:
        erep.fail("no <ORIGIN>")
    else:
        dv = org.find("DimVals")
        for k, v in dv.attrib.items():
            idx = int(k[1:])
            if idx >= dims:
                erep.fail("ORIGIN attribute %s outside dimensions" % k)
                continue
            d = robot.dofs[idx]
            if not (d["lo"] - 1e-9 <= float(v) <= d["hi"] + 1e-9):
                erep.fail("ORIGIN d%d=%s outside DOF range [%.4f, %.4f]" % (idx, v, d["lo"], d["hi"]))
        erep.note("%d eigengrasps of dimension %d, ORIGIN inside DOF ranges" % (len(egs), dims))
    erep.done()


def check_virtual(robot, meshes, rep):
    path = robot.virtual
    vrep = Report(path)
    root = ET.parse(path).getroot()
    vcs = root.findall("virtual_contact")
    declared = int(root.findtext("num_contacts", "-1"))
    if declared != len(vcs):
        vrep.fail("num_contacts=%d but %d contacts present" % (declared, len(vcs)))
    worst_d, worst_n = 0.0, 1.0
    counts = {}
    for i, vc in enumerate(vcs):
        f = int(vc.findtext("finger_number"))
        l = int(vc.findtext("link_number"))
        counts[(f, l)] = counts.get((f, l), 0) + 1
        if f == -1:
            if l != 0:
                vrep.fail("contact %d: palm contact with link_number %d" % (i, l))
            mesh = meshes.get("palm")
        elif 0 <= f < len(robot.chains) and 0 <= l < len(robot.chains[f]["links"]):
            mesh = meshes.get((f, l))
        else:
            vrep.fail("contact %d references missing chain %d / link %d" % (i, f, l))
            continue
        edges = vc.find("friction_edges").findall("friction_edge")
        if len(edges) != int(vc.findtext("num_friction_edges")):
            vrep.fail("contact %d: num_friction_edges mismatch" % i)
        for e in edges:
            if len(e.text.split()) != 6:
                vrep.fail("contact %d: friction_edge needs 6 numbers" % i)
        loc = tuple(float(x) for x in vc.findtext("location").split())
        nrm = tuple(float(x) for x in vc.findtext("normal").split())
        if abs(length(nrm) - 1.0) > 1e-3:
            vrep.fail("contact %d: normal not unit length" % i)
        w, x, y, z = (float(v) for v in vc.findtext("rotation").split())
        zaxis = (2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y))
        if dot(zaxis, nrm) < 0.999:
            vrep.fail("contact %d: rotation z axis does not match the normal" % i)
        if float(vc.findtext("sCof")) < 0:
            vrep.fail("contact %d: negative sCof" % i)
        if mesh is not None:
            d, fi = nearest_surface(mesh, loc)
            worst_d = max(worst_d, d)
            # compare with the average normal of faces close to the point
            acc = (0.0, 0.0, 0.0)
            for fj, (a, b, c) in enumerate(mesh.faces):
                q = closest_point_triangle(loc, mesh.verts[a], mesh.verts[b], mesh.verts[c])
                if length(sub(q, loc)) < d + 0.3:
                    acc = add(acc, mesh.normals[fj])
            nd = dot(mul(acc, 1.0 / max(length(acc), 1e-12)), nrm)
            worst_n = min(worst_n, nd)
            if d > 0.5:
                vrep.fail("contact %d (chain %d link %d) is %.2f mm from the link surface" % (i, f, l, d))
            if nd < 0.9:
                vrep.fail("contact %d (chain %d link %d) normal disagrees with surface normal (cos %.2f)"
                          % (i, f, l, nd))
    vrep.note("%d contacts, max distance to surface %.3f mm, min cos(normal, surface normal) %.3f"
              % (len(vcs), worst_d, worst_n))
    vrep.done()


def check_robot(path, fk_vectors=None):
    rep = Report(path)
    try:
        robot = load_robot(path, rep)
    except Exception as e:  # noqa
        rep.fail("cannot load robot: %s" % e)
        rep.done()
        return
    rep.note("type %s, DBName %s, %d DOFs, %d chains, %d links"
             % (robot.type, robot.name, len(robot.dofs), len(robot.chains),
                sum(len(c["links"]) for c in robot.chains)))
    for i, d in enumerate(robot.dofs):
        if d["lo"] > d["hi"]:
            rep.fail("DOF %d has an empty range" % i)
    if robot.approach is not None and length(robot.approach[1]) < 1e-9:
        rep.fail("approach direction is zero")
    for label, p in (("eigenGrasps", robot.eigen), ("virtualContacts", robot.virtual)):
        if p is None or not os.path.isfile(p):
            rep.fail("%s file missing" % label)
    rep.done()

    meshes = {"palm": check_body(robot.palm)}
    for ci, ch in enumerate(robot.chains):
        for li, (lf, _) in enumerate(ch["links"]):
            if lf not in _body_cache:
                _body_cache[lf] = check_body(lf)
            meshes[(ci, li)] = _body_cache[lf]
    if robot.eigen and os.path.isfile(robot.eigen):
        check_eigen(robot, rep)
    if robot.virtual and os.path.isfile(robot.virtual):
        check_virtual(robot, meshes, rep)

    # kinematics and self-collision at DOF values 0
    krep = Report(path)
    if fk_vectors:
        for q, expect in fk_vectors:
            poses, _ = link_poses(robot, q)
            for (ci, li), target in expect.items():
                got = poses[(ci, li)][1]
                if length(sub(got, target)) > 0.01:
                    krep.fail("FK at %s: chain %d link %d at (%.3f %.3f %.3f), expected %s"
                              % (q, ci, li, got[0], got[1], got[2], target))
        krep.note("FK test vectors of graspit-notes 1.5 reproduced")
    q0 = [0.0] * len(robot.dofs)
    poses, _ = link_poses(robot, q0)
    world = {"palm": meshes["palm"]}
    for key, tf in poses.items():
        if meshes.get(key) is not None:
            world[key] = meshes[key].transformed(tf)
    keys = ["palm"] + sorted(k for k in world if k != "palm")
    tested = 0
    for i in range(len(keys)):
        for j in range(i + 1, len(keys)):
            a, b = keys[i], keys[j]
            if a != "palm" and b != "palm" and a[0] == b[0]:
                continue  # same chain: disabled
            if a == "palm" and b[1] == 0:
                continue  # link 0 vs palm: disabled
            if world[a] is None or world[b] is None:
                continue
            tested += 1
            hit, _ = meshes_intersect(world[a], world[b])
            if hit:
                krep.fail("at DOF 0, %s intersects %s" % (a, b))
    krep.note("self-collision at DOF 0: %d enabled link pairs tested" % tested)
    krep.path = path + " [kinematics]"
    krep.done()


BARRETT_FK = [
    ([0.0, 0.0, 0.0, 0.0], {(0, 0): (25, 50, -1), (0, 1): (25, 119.734, 5.101), (0, 2): (25, 158.625, 43.992),
                            (1, 0): (-25, 50, -1), (2, 0): (0, -119.734, 5.101), (2, 1): (0, -158.625, 43.992)}),
    ([1.13, 0.79, 0.79, 0.79], {(0, 0): (70.221, 21.333, -1), (0, 1): (110.691, 40.425, 52.830),
                                (0, 2): (97.522, 34.213, 105.867), (2, 0): (0, -94.748, 52.830),
                                (2, 1): (0, -80.187, 105.867)}),
]


def main():
    print("checking resources in %s" % ROOT)
    print("--- hands/barrett")
    check_robot(os.path.join(ROOT, "hands/barrett/barrett.xml"), BARRETT_FK)
    print("--- hands/human")
    check_robot(os.path.join(ROOT, "hands/human/human.xml"))
    print("--- objects")
    objdir = os.path.join(ROOT, "objects")
    names = sorted(f for f in os.listdir(objdir) if f.endswith(".xml"))
    for f in names:
        mesh = check_body(os.path.join(objdir, f))
        if mesh is not None:
            r = max(length(v) for v in mesh.verts)
            print("       maxRadius about cog (0,0,0): %.1f mm" % r)
    for f in sorted(os.listdir(objdir)):
        if f.endswith(".off") and f[:-4] + ".xml" not in names:
            failures.append("objects/%s: mesh without body xml" % f)
    print()
    if failures:
        print("%d FAILURE(S)" % len(failures))
        for f in failures:
            print("  " + f)
        return 1
    print("ALL CHECKS PASSED")
    return 0


if __name__ == "__main__":
    sys.exit(main())
