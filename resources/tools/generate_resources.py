#!/usr/bin/env python3
"""Generate EvoGrasp's built-in hands and objects in GraspIt! file format.

Everything here is generated from our own dimensions (no GraspIt data or
meshes are used).  Units: millimetres, degrees in XML, radians for DOF values
(eigengrasp files), grams for masses.

Run from anywhere:  python3 resources/tools/generate_resources.py
Output goes to resources/ (relative to this script).  The output is
deterministic: re-running produces byte-identical files.

Standard library only.
"""

import math
import os

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))

# Objects stand upright along this axis.  GraspIt's own glass.iv stands along
# +y (Inventor convention); EvoGrasp's built-in objects use +z.
OBJECT_UP_AXIS = "z"


# ---------------------------------------------------------------------------
# small vector / matrix helpers
# ---------------------------------------------------------------------------

def vadd(a, b):
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


def vsub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def vmul(a, s):
    return (a[0] * s, a[1] * s, a[2] * s)


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def norm(a):
    return math.sqrt(dot(a, a))


def unit(a):
    n = norm(a)
    return (a[0] / n, a[1] / n, a[2] / n)


def mat_vec(m, v):
    return tuple(m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2] for i in range(3))


def mat_mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def rot_axis(axis, deg):
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    if axis == "x":
        return [[1, 0, 0], [0, c, -s], [0, s, c]]
    if axis == "y":
        return [[c, 0, s], [0, 1, 0], [-s, 0, c]]
    return [[c, -s, 0], [s, c, 0], [0, 0, 1]]


def columns(x, y, z):
    return [[x[0], y[0], z[0]], [x[1], y[1], z[1]], [x[2], y[2], z[2]]]


def euler_zyx(m):
    """Angles (deg) so that m = Rz(a) * Ry(b) * Rx(c)."""
    b = math.asin(max(-1.0, min(1.0, -m[2][0])))
    a = math.atan2(m[1][0], m[0][0])
    c = math.atan2(m[2][1], m[2][2])
    return math.degrees(a), math.degrees(b), math.degrees(c)


def fmt(x, digits=4):
    s = "%.*f" % (digits, x)
    if "." in s:
        s = s.rstrip("0").rstrip(".")
    if s in ("-0", ""):
        s = "0"
    return s


def fmt6(x):
    s = "%.6f" % x
    if s.startswith("-") and float(s) == 0.0:
        s = s[1:]
    return s


# ---------------------------------------------------------------------------
# mesh primitives.  A mesh is (vertices, faces); faces are CCW seen from outside
# ---------------------------------------------------------------------------

class Mesh:
    def __init__(self, verts=None, faces=None):
        self.verts = list(verts or [])
        self.faces = list(faces or [])

    def add(self, other):
        off = len(self.verts)
        self.verts.extend(other.verts)
        self.faces.extend((a + off, b + off, c + off) for a, b, c in other.faces)
        return self

    def transformed(self, fn):
        return Mesh([fn(v) for v in self.verts], self.faces)

    def translated(self, t):
        return self.transformed(lambda v: vadd(v, t))

    def signed_volume(self):
        vol = 0.0
        for a, b, c in self.faces:
            vol += dot(self.verts[a], cross(self.verts[b], self.verts[c]))
        return vol / 6.0

    def oriented_outward(self):
        """Flip all faces if the (single, closed) component is inside-out."""
        if self.signed_volume() < 0:
            return Mesh(self.verts, [(a, c, b) for a, b, c in self.faces])
        return self

    def bbox(self):
        return [(min(v[i] for v in self.verts), max(v[i] for v in self.verts)) for i in range(3)]


def surface_of_revolution(profile, segments):
    """Revolve a profile [(r, z), ...] about the z axis.

    The profile must start and end on the axis (r == 0).  Interior points with
    r == 0 are not allowed.  Returns a closed mesh oriented outward."""
    verts, faces = [], []
    rings = []
    for (r, z) in profile:
        if r <= 1e-9:
            rings.append([len(verts)] * segments)
            verts.append((0.0, 0.0, z))
        else:
            ring = []
            for k in range(segments):
                phi = 2.0 * math.pi * k / segments
                ring.append(len(verts))
                verts.append((r * math.cos(phi), r * math.sin(phi), z))
            rings.append(ring)
    for i in range(len(rings) - 1):
        a, b = rings[i], rings[i + 1]
        for k in range(segments):
            k1 = (k + 1) % segments
            if a[k] != a[k1]:                 # a is a ring (b may be a pole)
                faces.append((a[k], a[k1], b[k1]))
            if b[k] != b[k1]:                 # b is a ring (a may be a pole)
                faces.append((a[k], b[k1], b[k]))
    return Mesh(verts, faces).oriented_outward()


def arc(center, radius, a0, a1, n):
    """Points (r, z) on a circular arc in the profile plane, angles in degrees."""
    pts = []
    for i in range(n + 1):
        t = math.radians(a0 + (a1 - a0) * i / n)
        pts.append((center[0] + radius * math.cos(t), center[1] + radius * math.sin(t)))
    return pts


def dedupe_profile(profile):
    out = []
    for p in profile:
        if not out or abs(out[-1][0] - p[0]) > 1e-9 or abs(out[-1][1] - p[1]) > 1e-9:
            out.append(p)
    return out


def capsule(length, radius, segments=20, cap_rings=6):
    """Capsule along the z axis, cylinder part z in [0, length]."""
    prof = arc((0.0, 0.0), radius, -90, 0, cap_rings)
    prof += arc((0.0, length), radius, 0, 90, cap_rings)
    prof[0] = (0.0, -radius)
    prof[-1] = (0.0, length + radius)
    return surface_of_revolution(dedupe_profile(prof), segments)


def axis_samples(h, r, n_flat, n_round):
    """Cube-grid coordinates on [-(h+r), h+r] with rows at +-h."""
    coords = []
    for i in range(n_round):
        coords.append(-h - r + r * i / n_round)
    for i in range(n_flat + 1):
        coords.append(-h + 2.0 * h * i / n_flat if n_flat > 0 else -h)
    for i in range(1, n_round + 1):
        coords.append(h + r * i / n_round)
    out = []
    for c in coords:
        if not out or abs(out[-1] - c) > 1e-9:
            out.append(c)
    return out


def rounded_box(lo, hi, radius, n_flat=(6, 3, 3), n_round=3):
    """Box [lo, hi] (outer extent) with all edges rounded by `radius`.

    Built as a cube grid projected onto the Minkowski sum of the inner box and
    a sphere."""
    half = [(hi[i] - lo[i]) / 2.0 - radius for i in range(3)]
    ctr = [(hi[i] + lo[i]) / 2.0 for i in range(3)]
    assert min(half) >= 0.0, "radius too large for box"
    axes = [axis_samples(half[i], radius, max(1, n_flat[i]) if half[i] > 0 else 0, n_round)
            for i in range(3)]
    index = {}
    verts, faces = [], []

    def vid(ijk):
        if ijk not in index:
            p = [axes[d][ijk[d]] for d in range(3)]
            q = [max(-half[d], min(half[d], p[d])) for d in range(3)]
            off = [p[d] - q[d] for d in range(3)]
            ln = math.sqrt(sum(o * o for o in off))
            s = radius / ln
            index[ijk] = len(verts)
            verts.append(tuple(ctr[d] + q[d] + off[d] * s for d in range(3)))
        return index[ijk]

    n = [len(a) - 1 for a in axes]
    for d in range(3):
        u, v = (d + 1) % 3, (d + 2) % 3
        for side in (0, n[d]):
            for i in range(n[u]):
                for j in range(n[v]):
                    def g(a, b):
                        ijk = [0, 0, 0]
                        ijk[d], ijk[u], ijk[v] = side, a, b
                        return vid(tuple(ijk))
                    q00, q10, q11, q01 = g(i, j), g(i + 1, j), g(i + 1, j + 1), g(i, j + 1)
                    if side == n[d]:
                        faces += [(q00, q10, q11), (q00, q11, q01)]
                    else:
                        faces += [(q00, q11, q10), (q00, q01, q11)]
    return Mesh(verts, faces).oriented_outward()


def torus_segment(major, minor, a0, a1, n_major=24, n_minor=16):
    """Tube of radius `minor` along a circle of radius `major` in the xz plane
    (centre at the origin), from angle a0 to a1 (deg, measured from +x toward
    +z), closed with flat end caps."""
    verts, faces = [], []
    rings = []
    for i in range(n_major + 1):
        t = math.radians(a0 + (a1 - a0) * i / n_major)
        c = (major * math.cos(t), 0.0, major * math.sin(t))
        radial = (math.cos(t), 0.0, math.sin(t))
        ring = []
        for k in range(n_minor):
            p = 2.0 * math.pi * k / n_minor
            d = vadd(vmul(radial, math.cos(p)), (0.0, math.sin(p), 0.0))
            ring.append(len(verts))
            verts.append(vadd(c, vmul(d, minor)))
        rings.append((ring, c))
    for i in range(n_major):
        a, b = rings[i][0], rings[i + 1][0]
        for k in range(n_minor):
            k1 = (k + 1) % n_minor
            faces += [(a[k], b[k], b[k1]), (a[k], b[k1], a[k1])]
    for idx, flip in ((0, False), (n_major, True)):
        ring, c = rings[idx]
        ci = len(verts)
        verts.append(c)
        for k in range(n_minor):
            k1 = (k + 1) % n_minor
            faces.append((ci, ring[k1], ring[k]) if flip else (ci, ring[k], ring[k1]))
    # fix the orientation of the whole (single) component
    return Mesh(verts, faces).oriented_outward()


# ---------------------------------------------------------------------------
# writers
# ---------------------------------------------------------------------------

def write_text(rel, text):
    path = os.path.join(ROOT, rel)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", newline="\n") as f:
        f.write(text)
    return path


def write_off(rel, mesh):
    lines = ["OFF", "%d %d 0" % (len(mesh.verts), len(mesh.faces))]
    for v in mesh.verts:
        lines.append("%s %s %s" % (fmt(v[0]), fmt(v[1]), fmt(v[2])))
    for f in mesh.faces:
        lines.append("3 %d %d %d" % f)
    write_text(rel, "\n".join(lines) + "\n")
    print("  %-45s %5d vertices %5d triangles" % (rel, len(mesh.verts), len(mesh.faces)))


def write_body_xml(rel, off_name, material, mass, cog=None, youngs=None):
    out = ['<?xml version="1.0" ?>', "<root>", "    <material>%s</material>" % material]
    if youngs is not None:
        out.append("    <youngs>%s</youngs>" % youngs)
    out.append("    <mass>%s</mass>" % fmt(mass))
    if cog is not None:
        out.append("    <cog>%s %s %s</cog>" % tuple(fmt(c) for c in cog))
    out.append('    <geometryFile type="off">%s</geometryFile>' % off_name)
    out.append("</root>")
    write_text(rel, "\n".join(out) + "\n")


def dof_xml(dtype, velocity, effort, dragger, breakaway=None):
    out = ['    <dof type="%s">' % dtype,
           "        <defaultVelocity>%s</defaultVelocity>" % velocity,
           "        <maxEffort>%s</maxEffort>" % effort,
           "        <Kp>1.0e+11</Kp>",
           "        <Kd>1.0e+7</Kd>",
           "        <draggerScale>%s</draggerScale>" % dragger]
    if breakaway is not None:
        out.append("        <breakAwayTorque>%s</breakAwayTorque>" % breakaway)
    out.append("    </dof>")
    return out


def joint_xml(theta, a, alpha, lo, hi, d="0"):
    return ['        <joint type="Revolute">',
            "            <theta>%s</theta>" % theta,
            "            <d>%s</d>" % d,
            "            <a>%s</a>" % fmt(a),
            "            <alpha>%s</alpha>" % fmt(alpha),
            "            <minValue>%s</minValue>" % fmt(lo),
            "            <maxValue>%s</maxValue>" % fmt(hi),
            "            <viscousFriction>5.0e+7</viscousFriction>",
            "        </joint>"]


def transform_xml(translation, rotations):
    out = ["        <transform>",
           "            <translation>%s %s %s</translation>" % tuple(fmt(t) for t in translation)]
    for ang, ax in rotations:
        if ang == 0:
            continue
        out.append("            <rotation>%s %s</rotation>" % (fmt(ang), ax))
    out.append("        </transform>")
    return out


def write_eigen_xml(rel, dims, eigs, origin):
    """eigs: list of (eigenvalue, {dof: value}); vectors are normalised here."""
    out = ['<?xml version="1.0" ?>', '<EigenGrasps dimensions="%d">' % dims]
    for ev, vec in eigs:
        n = math.sqrt(sum(v * v for v in vec.values()))
        attrs = " ".join('d%d="%s"' % (k, fmt(vec[k] / n, 6)) for k in sorted(vec) if vec[k] != 0)
        out += ["    <EG>", '        <EigenValue value="%s"/>' % fmt(ev),
                "        <DimVals %s/>" % attrs, "    </EG>"]
    attrs = " ".join('d%d="%s"' % (k, fmt(origin[k], 6)) for k in range(dims))
    out += ["    <ORIGIN>", '        <EigenValue value="0.0"/>',
            "        <DimVals %s/>" % attrs, "    </ORIGIN>", "</EigenGrasps>"]
    write_text(rel, "\n".join(out) + "\n")


def friction_edges_point():
    """8-edge linearised Coulomb cone (point contact with friction, no torsion)."""
    return [(math.cos(math.radians(t)), math.sin(math.radians(t)), 0, 0, 0, 0)
            for t in range(0, 360, 45)]


def friction_edges_soft(e_tau):
    """20-edge linearised friction ellipsoid (soft finger), graspit-notes 9.2."""
    edges = []
    for phi_deg, count in ((90, 1), (45, 5), (0, 8), (-45, 5), (-90, 1)):
        phi = math.radians(phi_deg)
        den = math.sqrt(math.cos(phi) ** 2 + math.sin(phi) ** 2 / (e_tau * e_tau))
        for k in range(count):
            th = 2.0 * math.pi * k / count
            edges.append((math.cos(th) * math.cos(phi) / den, math.sin(th) * math.cos(phi) / den,
                          0, 0, 0, math.sin(phi) / den))
    return edges


def contact_frame_quaternion(n):
    """Quaternion (w x y z) of a frame whose z axis is the normal n."""
    z = unit(n)
    ref = (1.0, 0.0, 0.0) if abs(z[0]) < 0.9 else (0.0, 0.0, 1.0)
    x = unit(cross(ref, z))
    y = cross(z, x)
    m = columns(x, y, z)
    tr = m[0][0] + m[1][1] + m[2][2]
    if tr > 0:
        s = math.sqrt(tr + 1.0) * 2
        q = (0.25 * s, (m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s)
    elif m[0][0] > m[1][1] and m[0][0] > m[2][2]:
        s = math.sqrt(1.0 + m[0][0] - m[1][1] - m[2][2]) * 2
        q = ((m[2][1] - m[1][2]) / s, 0.25 * s, (m[0][1] + m[1][0]) / s, (m[0][2] + m[2][0]) / s)
    elif m[1][1] > m[2][2]:
        s = math.sqrt(1.0 + m[1][1] - m[0][0] - m[2][2]) * 2
        q = ((m[0][2] - m[2][0]) / s, (m[0][1] + m[1][0]) / s, 0.25 * s, (m[1][2] + m[2][1]) / s)
    else:
        s = math.sqrt(1.0 + m[2][2] - m[0][0] - m[1][1]) * 2
        q = ((m[1][0] - m[0][1]) / s, (m[0][2] + m[2][0]) / s, (m[1][2] + m[2][1]) / s, 0.25 * s)
    return q


def write_virtual_contacts(rel, robot_name, contacts):
    """contacts: list of (finger, link, location, normal, sCof, edges)."""
    out = ['<?xml version="1.0" ?>', "<virtual_contacts>",
           "  <robot_name>%s</robot_name>" % robot_name,
           "  <num_contacts>%d</num_contacts>" % len(contacts)]
    for finger, link, loc, normal, scof, edges in contacts:
        n = unit(normal)
        q = contact_frame_quaternion(n)
        out += ["  <virtual_contact>",
                "    <finger_number>%d</finger_number>" % finger,
                "    <link_number>%d</link_number>" % link,
                "    <num_friction_edges>%d</num_friction_edges>" % len(edges),
                "    <friction_edges>"]
        for e in edges:
            out.append("      <friction_edge>%s</friction_edge>" % " ".join(fmt6(v) for v in e))
        out += ["    </friction_edges>",
                "    <location>%s</location>" % " ".join(fmt6(v) for v in loc),
                "    <!--w, x, y, z -->",
                "    <rotation>%s</rotation>" % " ".join(fmt6(v) for v in q),
                "    <!--x, y, z -->",
                "    <translation>%s</translation>" % " ".join(fmt6(v) for v in loc),
                "    <!--x, y, z -->",
                "    <normal>%s</normal>" % " ".join(fmt6(v) for v in n),
                "    <sCof>%s</sCof>" % fmt6(scof),
                "  </virtual_contact>"]
    out.append("</virtual_contacts>")
    write_text(rel, "\n".join(out) + "\n")


# ---------------------------------------------------------------------------
# Barrett BH8-series hand (kinematically equivalent to GraspIt's Barrett)
# ---------------------------------------------------------------------------

BARRETT_PROX_A = 70.0
BARRETT_DIST_A = 55.0
BARRETT_KNUCKLE_A = 50.0


def barrett_meshes():
    # Palm: rounded box, top face (the grasping face) at z = 0, 90 mm across,
    # 50 mm deep.  |y| is kept below the proximal joint axes (y = +-50) minus
    # the proximal link's end radius so the fingers clear it.
    palm = rounded_box((-45.0, -36.0, -50.0), (45.0, 36.0, 0.0), 9.0, n_flat=(8, 6, 4), n_round=4)
    # Link frames: x along the link toward its distal joint (frame origin at
    # the distal end), z = the next joint axis, +y = closing (inner) side.
    knuckle = rounded_box((-58.0, -8.0, -9.0), (6.0, 7.0, 9.0), 5.0, n_flat=(8, 2, 2), n_round=3)
    proximal = rounded_box((-79.0, -11.0, -12.0), (8.0, 11.0, 12.0), 7.0, n_flat=(9, 2, 2), n_round=4)
    distal = rounded_box((-64.0, -10.0, -11.0), (0.0, 10.0, 11.0), 7.0, n_flat=(8, 2, 2), n_round=4)
    return palm, knuckle, proximal, distal


def generate_barrett():
    base = "hands/barrett"
    palm, knuckle, proximal, distal = barrett_meshes()
    parts = [("palm", palm, "plastic", 1000.0), ("link1", knuckle, "wood", 200.0),
             ("link2", proximal, "wood", 100.0), ("link3", distal, "wood", 100.0)]
    for name, mesh, material, mass in parts:
        write_off("%s/iv/%s.off" % (base, name), mesh)
        write_body_xml("%s/iv/%s.xml" % (base, name), name + ".off", material, mass)

    out = ['<?xml version="1.0" ?>', '<robot type="Barrett" DBName="Barrett">',
           "    <palm>palm.xml</palm>"]
    out += dof_xml("r", "0.0", "5.0e+10", 20)
    out += dof_xml("b", "1.0", "2.5e+9", 20, "0.5")
    out += dof_xml("b", "1.0", "2.5e+9", 20, "0.5")
    out += dof_xml("b", "1.0", "5.0e+9", 20, "0.5")
    for chain, (tx, rots, alpha, fdof) in enumerate(
            [(25.0, [(180, "y")], -90, 1), (-25.0, [], 90, 2)]):
        out.append("    <chain>")
        out += transform_xml((tx, 0.0, -1.0), rots)
        out += joint_xml("d0+90", BARRETT_KNUCKLE_A, alpha, 0, 180)
        out += joint_xml("d%d+5" % fdof, BARRETT_PROX_A, 0, 0, 144)
        out += joint_xml("d%d*0.333333333+40" % fdof, BARRETT_DIST_A, 0, 0, 144)
        out += ['        <link dynamicJointType="Revolute">link1.xml</link>',
                '        <link dynamicJointType="Revolute">link2.xml</link>',
                '        <link dynamicJointType="Revolute">link3.xml</link>',
                "    </chain>"]
    out.append("    <chain>")
    out += transform_xml((0.0, -50.0, -1.0), [(-90, "y"), (-90, "z")])
    out += joint_xml("d3+5", BARRETT_PROX_A, 0, 0, 144)
    out += joint_xml("d3*0.333333333+40", BARRETT_DIST_A, 0, 0, 144)
    out += ['        <link dynamicJointType="Revolute">link2.xml</link>',
            '        <link dynamicJointType="Revolute">link3.xml</link>',
            "    </chain>",
            "    <approachDirection>",
            "        <referenceLocation>0 0 0</referenceLocation>",
            "        <direction>0 0 1</direction>",
            "    </approachDirection>",
            "    <eigenGrasps>eigen/barrett_eigen.xml</eigenGrasps>",
            "    <virtualContacts>virtual/contacts.xml</virtualContacts>",
            "</robot>"]
    write_text(base + "/barrett.xml", "\n".join(out) + "\n")

    write_eigen_xml(base + "/eigen/barrett_eigen.xml", 4,
                    [(0.6, {0: 1.0}), (0.4, {1: 1.0, 2: 1.0, 3: 1.0})],
                    [math.radians(60.0), 0.8, 0.8, 0.8])

    # Virtual contacts, on our mesh surfaces (link frames).
    pad = friction_edges_soft(1.64)
    tip = friction_edges_point()
    prox_y = 11.0   # inner face of the proximal link
    dist_y = 10.0   # inner face of the distal link
    # distal tip: rounded corner of the distal link (inner box corner + r at 45 deg)
    r = 7.0
    tip_loc = (-7.0 + r * math.cos(math.radians(45)), 3.0 + r * math.sin(math.radians(45)), 0.0)
    contacts = []
    for finger, prox_link, dist_link in ((0, 1, 2), (1, 1, 2), (2, 0, 1)):
        contacts.append((finger, prox_link, (-22.0, prox_y, 0.0), (0, 1, 0), 0.2, pad))
        contacts.append((finger, prox_link, (-52.0, prox_y, 0.0), (0, 1, 0), 0.2, pad))
        contacts.append((finger, dist_link, (-14.0, dist_y, 0.0), (0, 1, 0), 0.2, pad))
        contacts.append((finger, dist_link, (-42.0, dist_y, 0.0), (0, 1, 0), 0.2, pad))
        contacts.append((finger, dist_link, tip_loc, (1, 1, 0), 1.0, tip))
    for x in (20.0, -20.0):
        for y in (-12.0, 12.0):
            contacts.append((-1, 0, (x, y, 0.0), (0, 0, 1), 0.2, pad))
    write_virtual_contacts(base + "/virtual/contacts.xml", "Barrett", contacts)


# ---------------------------------------------------------------------------
# 20-DOF human hand (our own kinematics; right hand)
# Palm frame: origin at the wrist, fingers along +x, palm face toward +z,
# thumb on the -y side.
# ---------------------------------------------------------------------------

# name, MCP position, splay (deg about palm z), abduction limit, phalanx
# lengths (proximal, middle, distal), phalanx radii
HUMAN_FINGERS = [
    ("index", (88.0, -27.0, 0.0), -6.0, 20.0, (45.0, 25.0, 20.0), (8.5, 7.5, 7.0)),
    ("mid", (92.0, -8.0, 0.0), 0.0, 10.0, (50.0, 30.0, 22.0), (8.5, 7.5, 7.0)),
    ("ring", (88.0, 11.0, 0.0), 6.0, 20.0, (47.0, 28.0, 21.0), (8.0, 7.0, 6.5)),
    ("pinky", (80.0, 29.0, 0.0), 12.0, 30.0, (37.0, 21.0, 18.0), (7.0, 6.5, 6.0)),
]
HUMAN_THUMB_CMC = (22.0, -26.0, -2.0)
HUMAN_THUMB_LEN = (46.0, 32.0, 27.0)     # metacarpal, proximal, distal
HUMAN_THUMB_RAD = (10.0, 9.0, 8.0)
HUMAN_PALM = ((-5.0, -41.0, -13.0), (86.0, 40.0, 13.0), 7.0)
# eigengrasp ORIGIN: relaxed, half-open hand (rad)
HUMAN_ORIGIN = [0.0, 0.55, 0.6, 0.35,
                0.0, 0.55, 0.6, 0.35,
                0.05, 0.55, 0.6, 0.35,
                0.1, 0.55, 0.6, 0.35,
                0.3, 0.4, 0.3, 0.25]


def fk_chain(base, joints):
    """Frames (origin, rotation) after each DH joint; joints = (theta_rad, a, alpha_deg)."""
    p, r = base
    out = []
    for theta, a, alpha in joints:
        r = mat_mul(r, rot_axis("z", math.degrees(theta)))
        p = vadd(p, mat_vec(r, (a, 0.0, 0.0)))
        r = mat_mul(r, rot_axis("x", alpha))
        out.append((p, r))
    return out


def human_thumb_frame():
    """Chain base rotation and J1 alpha for the thumb.

    x0 = metacarpal direction at rest, z0 = J0 axis (near the palm normal:
    J0 swings the thumb toward the fingers), J1 axis = -y0 (J1 lifts the thumb
    toward the palm side), J2/J3 flexion axes chosen so that the closing side
    (+y of the link frames) faces the palm and the fingers."""
    x0 = unit((0.68, -0.68, 0.28))
    z0 = unit(vsub((0.0, 0.0, 1.0), vmul(x0, dot((0.0, 0.0, 1.0), x0))))
    y0 = cross(z0, x0)
    rot = columns(x0, y0, z0)
    a, b, c = [round(v, 2) for v in euler_zyx(rot)]
    rot = mat_mul(mat_mul(rot_axis("z", a), rot_axis("y", b)), rot_axis("x", c))
    x0 = (rot[0][0], rot[1][0], rot[2][0])
    y0 = (rot[0][1], rot[1][1], rot[2][1])
    z0 = (rot[0][2], rot[1][2], rot[2][2])
    # alpha of J1 sets the MCP/IP flexion axes.  Choose it (1 degree grid) so
    # that in the eigengrasp ORIGIN posture the thumb's distal pad (+y of its
    # link frame) faces the middle phalanx of the index finger (opposition).
    q = HUMAN_ORIGIN
    name, mcp, splay, _, lengths, _ = HUMAN_FINGERS[0]
    idx = fk_chain((mcp, rot_axis("z", splay)),
                   [(q[0], 0.0, 90.0), (q[1], lengths[0], 0.0), (q[2], lengths[1], 0.0)])[-1][0]
    base = (HUMAN_THUMB_CMC, rot)
    best = None
    for alpha in range(-180, 180):
        frames = fk_chain(base, [(q[16], 0.0, 90.0), (q[17], HUMAN_THUMB_LEN[0], alpha),
                                 (q[18], HUMAN_THUMB_LEN[1], 0.0), (q[19], HUMAN_THUMB_LEN[2], 0.0)])
        p, r = frames[-1]
        pad = (r[0][1], r[1][1], r[2][1])
        score = dot(pad, unit(vsub(idx, p)))
        if best is None or score > best[0] + 1e-12:
            best = (score, alpha)
    alpha = float(best[1])
    return [(a, "z"), (b, "y"), (c, "x")], alpha


def human_meshes():
    lo, hi, r = HUMAN_PALM
    palm = rounded_box(lo, hi, r, n_flat=(9, 8, 2), n_round=4)
    links = {}
    rot_x = lambda v: (-v[2], v[1], v[0])  # Ry(-90): capsule +z axis -> link -x axis

    def phalanx(length, radius, distal):
        # body from the proximal joint (x = -length) to the distal joint (x = 0);
        # a distal phalanx ends with its tip at x = 0.
        start = -length
        end = -radius if distal else 0.0
        cap = capsule(end - start, radius, segments=20, cap_rings=6)
        return cap.transformed(rot_x).translated((end, 0.0, 0.0))

    for name, _, _, _, lengths, radii in HUMAN_FINGERS:
        for i in range(3):
            links["%s%d" % (name, i + 1)] = phalanx(lengths[i], radii[i], i == 2)
    for i in range(3):
        links["thumb%d" % (i + 1)] = phalanx(HUMAN_THUMB_LEN[i], HUMAN_THUMB_RAD[i], i == 2)
    return palm, links


def generate_human():
    base = "hands/human"
    palm, links = human_meshes()
    write_off(base + "/iv/palm.off", palm)
    write_body_xml(base + "/iv/palm.xml", "palm.off", "plastic", 150.0)
    for name in sorted(links):
        write_off("%s/iv/%s.off" % (base, name), links[name])
        distal = name.endswith("3")
        write_body_xml("%s/iv/%s.xml" % (base, name), name + ".off",
                       "rubber" if distal else "plastic", 150.0,
                       youngs="1.5e6" if distal else None)

    out = ['<?xml version="1.0" ?>', '<robot type="Hand" DBName="HumanHand">',
           "    <palm>palm.xml</palm>"]
    for chain in range(5):
        for j in range(4):
            vel = "0.0" if (j == 0 or (chain == 4 and j == 1)) else "1.0"
            effort = "2.5e+9" if (j == 1 and chain < 4) else "5.0e+9"
            out += dof_xml("r", vel, effort, 15)
    for chain, (name, mcp, splay, abd, lengths, _) in enumerate(HUMAN_FINGERS):
        d = 4 * chain
        out.append("    <chain>")
        out += transform_xml(mcp, [(splay, "z")])
        out += joint_xml("d%d" % d, 0.0, 90, -abd, abd)
        out += joint_xml("d%d" % (d + 1), lengths[0], 0, -10, 90)
        out += joint_xml("d%d" % (d + 2), lengths[1], 0, -10, 90)
        out += joint_xml("d%d" % (d + 3), lengths[2], 0, -10, 90)
        out += ['        <link dynamicJointType="Universal">%s1.xml</link>' % name,
                '        <link dynamicJointType="Revolute">%s2.xml</link>' % name,
                '        <link dynamicJointType="Revolute">%s3.xml</link>' % name,
                "    </chain>"]
    rots, alpha1 = human_thumb_frame()
    out.append("    <chain>")
    out += transform_xml(HUMAN_THUMB_CMC, rots)
    out += joint_xml("d16", 0.0, 90, -20, 50)
    out += joint_xml("d17", HUMAN_THUMB_LEN[0], alpha1, -20, 60)
    out += joint_xml("d18", HUMAN_THUMB_LEN[1], 0, -10, 80)
    out += joint_xml("d19", HUMAN_THUMB_LEN[2], 0, -15, 90)
    out += ['        <link dynamicJointType="Universal">thumb1.xml</link>',
            '        <link dynamicJointType="Revolute">thumb2.xml</link>',
            '        <link dynamicJointType="Revolute">thumb3.xml</link>',
            "    </chain>"]
    (lo, hi, _) = HUMAN_PALM
    centre = ((lo[0] + hi[0]) / 2.0, (lo[1] + hi[1]) / 2.0, hi[2])
    out += ["    <approachDirection>",
            "        <referenceLocation>%s %s %s</referenceLocation>" % tuple(fmt(c) for c in centre),
            "        <direction>0 0 1</direction>",
            "    </approachDirection>",
            "    <eigenGrasps>eigen/human_eigen.xml</eigenGrasps>",
            "    <virtualContacts>virtual/contacts.xml</virtualContacts>",
            "</robot>"]
    write_text(base + "/human.xml", "\n".join(out) + "\n")

    # Eigengrasps (synergies), DOF order: per finger abd, MCP, PIP, DIP; thumb
    # J0 (swing toward fingers), J1 (lift to palm side), MCP, IP.
    def vec(**kw):
        return {int(k[1:]): v for k, v in kw.items()}
    fingers = range(4)
    flex_all = {}
    for f in fingers:
        flex_all.update({4 * f + 1: 1.0, 4 * f + 2: 0.8, 4 * f + 3: 0.5})
    flex_all.update({16: 0.5, 17: 0.4, 18: 0.6, 19: 0.5})
    opposition = {16: 1.0, 17: 0.9, 18: 0.3, 19: 0.2, 1: 0.15, 5: 0.1}
    spread = {0: -1.0, 4: 0.0, 8: 0.6, 12: 1.0, 16: -0.4}
    prox_dist = {}
    for f in fingers:
        prox_dist.update({4 * f + 1: 1.0, 4 * f + 2: -0.7, 4 * f + 3: -0.6})
    prox_dist.update({18: 0.5, 19: -0.5})
    pinch = {1: 0.8, 2: 0.5, 3: 0.2, 5: 0.3, 9: -0.3, 13: -0.5, 16: 0.6, 17: 0.6, 18: 0.4, 19: 0.3}
    ulnar = {}
    for f, w in zip(fingers, (-0.6, -0.2, 0.6, 1.0)):
        ulnar.update({4 * f + 1: w, 4 * f + 2: 0.8 * w, 4 * f + 3: 0.5 * w})
    eigs = [(0.40, flex_all), (0.20, opposition), (0.12, spread), (0.10, prox_dist),
            (0.08, pinch), (0.05, ulnar)]
    origin = HUMAN_ORIGIN
    write_eigen_xml(base + "/eigen/human_eigen.xml", 20, eigs, origin)

    soft_pad = friction_edges_soft(1.55)
    soft_tip = friction_edges_soft(2.1)
    contacts = []
    for chain, (name, _, _, _, lengths, radii) in enumerate(HUMAN_FINGERS):
        for link in range(3):
            L, r = lengths[link], radii[link]
            x = -0.5 * L if link < 2 else -max(r, 0.45 * L)
            contacts.append((chain, link, (x, r, 0.0), (0, 1, 0),
                             1.0 if link == 2 else 0.2, soft_tip if link == 2 else soft_pad))
    for link in (1, 2):
        L, r = HUMAN_THUMB_LEN[link], HUMAN_THUMB_RAD[link]
        x = -0.5 * L if link < 2 else -max(r, 0.45 * L)
        contacts.append((4, link, (x, r, 0.0), (0, 1, 0),
                         1.0 if link == 2 else 0.2, soft_tip if link == 2 else soft_pad))
    for px in (22.0, 62.0):
        for py in (-20.0, 18.0):
            contacts.append((-1, 0, (px, py, HUMAN_PALM[1][2]), (0, 0, 1), 0.2, soft_pad))
    write_virtual_contacts(base + "/virtual/contacts.xml", "HumanHand", contacts)


# ---------------------------------------------------------------------------
# objects (surfaces of revolution about +z, centred on the origin)
# ---------------------------------------------------------------------------

def centre_vertically(mesh):
    (zlo, zhi) = mesh.bbox()[2]
    return mesh.translated((0.0, 0.0, -(zlo + zhi) / 2.0))


def to_up_axis(mesh):
    if OBJECT_UP_AXIS == "y":   # GraspIt/Inventor style: rotate +z onto +y
        return mesh.transformed(lambda v: (v[0], v[2], -v[1]))
    return mesh


def glass_mesh():
    h, r_bot, r_top, wall, bottom = 120.0, 28.0, 37.5, 2.5, 9.0
    z0, z1 = -h / 2.0, h / 2.0
    n = 12
    prof = [(0.0, z0)]
    prof += arc((r_bot - 3.0, z0 + 3.0), 3.0, -90, 0, 4)          # rounded foot edge
    for i in range(1, n + 1):                                      # outer wall
        t = i / n
        prof.append((r_bot + (r_top - r_bot) * t, z0 + 3.0 + (h - 3.0 - wall / 2.0) * t))
    prof += arc((r_top - wall / 2.0, z1 - wall / 2.0), wall / 2.0, 0, 180, 6)[1:]  # round rim
    ri_top, ri_bot, zb = r_top - wall, r_bot - wall * 1.1, z0 + bottom
    for i in range(1, n + 1):                                      # inner wall, downward
        t = i / n
        prof.append((ri_top + (ri_bot - ri_top) * t, z1 - wall / 2.0 - (z1 - wall / 2.0 - zb - 4.0) * t))
    prof += arc((ri_bot - 4.0, zb + 4.0), 4.0, 0, -90, 4)[1:]     # inner bottom fillet
    prof.append((0.0, zb))
    return surface_of_revolution(dedupe_profile(prof), 36)


def bottle_mesh():
    prof = [(0.0, -125.0)]
    prof += arc((31.0, -121.0), 4.0, -90, 0, 4)
    prof += [(35.0, -80.0), (35.0, -20.0), (35.0, 40.0)]
    for i in range(1, 13):                                          # shoulder
        t = i / 12.0
        s = 0.5 - 0.5 * math.cos(math.pi * t)
        prof.append((35.0 - (35.0 - 13.0) * s, 40.0 + 50.0 * t))
    prof += [(13.0, 100.0), (13.0, 110.0), (15.0, 111.0), (15.0, 123.0)]
    prof += arc((13.0, 123.0), 2.0, 0, 90, 3)[1:]
    prof.append((0.0, 125.0))
    return surface_of_revolution(dedupe_profile(prof), 40)


def cup_body(radius, height, wall, bottom, segments):
    z0, z1 = -height / 2.0, height / 2.0
    prof = [(0.0, z0)]
    prof += arc((radius - 4.0, z0 + 4.0), 4.0, -90, 0, 4)
    for i in range(1, 9):
        prof.append((radius, z0 + 4.0 + (height - 4.0 - wall / 2.0) * i / 8.0))
    prof += arc((radius - wall / 2.0, z1 - wall / 2.0), wall / 2.0, 0, 180, 6)[1:]
    ri, zb = radius - wall, z0 + bottom
    for i in range(1, 9):
        prof.append((ri, z1 - wall / 2.0 - (z1 - wall / 2.0 - zb - 5.0) * i / 8.0))
    prof += arc((ri - 5.0, zb + 5.0), 5.0, 0, -90, 4)[1:]
    prof.append((0.0, zb))
    return surface_of_revolution(dedupe_profile(prof), segments)


def mug_mesh():
    body = cup_body(40.0, 95.0, 5.0, 7.0, 40)
    # handle: tube radius 5.5 on a circle of radius 27 centred at x = 30.5;
    # its flat end caps sit inside the 5 mm wall (x ~ 36..39), so the handle is
    # a separate closed component fused into the body.
    handle = torus_segment(27.0, 5.5, -75.0, 75.0, n_major=24, n_minor=16).translated((30.5, 0.0, 0.0))
    return Mesh().add(body).add(handle)


def spray_bottle_mesh():
    prof = [(0.0, -145.0)]
    prof += arc((40.0, -140.0), 5.0, -90, 0, 4)
    for i in range(1, 11):                        # slightly waisted body
        z = -140.0 + 220.0 * i / 10.0
        prof.append((45.0 - 4.0 * math.sin(math.pi * i / 10.0), z))
    for i in range(1, 9):                         # shoulder to the neck
        t = i / 8.0
        s = 0.5 - 0.5 * math.cos(math.pi * t)
        prof.append((45.0 - 30.0 * s, 80.0 + 22.0 * t))
    prof += [(15.0, 108.0), (18.0, 109.0), (18.0, 128.0), (16.0, 130.0)]
    prof.append((0.0, 130.0))
    body = surface_of_revolution(dedupe_profile(prof), 32)
    head = rounded_box((-24.0, -14.0, 127.0), (48.0, 14.0, 160.0), 6.0, n_flat=(6, 2, 3), n_round=2)
    nozzle = capsule(12.0, 5.0, segments=16, cap_rings=4).transformed(
        lambda v: (v[2], v[1], -v[0])).translated((44.0, 0.0, 150.0))
    trigger = rounded_box((26.0, -8.0, 104.0), (36.0, 8.0, 131.0), 3.5, n_flat=(2, 2, 4), n_round=2)
    return Mesh().add(body).add(head).add(nozzle).add(trigger)


def frustum_box(bottom, top, height):
    """A box whose flat faces taper from half-sizes `bottom` to `top`: 8 corners, 12 triangles."""
    (bx, by), (tx, ty) = bottom, top
    verts = [(-bx, -by, 0.0), (bx, -by, 0.0), (bx, by, 0.0), (-bx, by, 0.0),
             (-tx, -ty, height), (tx, -ty, height), (tx, ty, height), (-tx, ty, height)]
    faces = [(0, 2, 1), (0, 3, 2), (4, 5, 6), (4, 6, 7)]
    for i in range(4):
        j = (i + 1) % 4
        faces += [(i, j, j + 4), (i, j + 4, i + 4)]
    return Mesh(verts, faces)


def generate_objects():
    # box and tapered_box: flat faces only, where a final-grasp search has no curvature to
    # slide along (the planners' test objects; not in the thesis).
    objs = [("glass", glass_mesh(), 200.0), ("bottle", bottle_mesh(), 400.0),
            ("mug", mug_mesh(), 300.0), ("spray_bottle", spray_bottle_mesh(), 500.0),
            ("box", frustum_box((35.0, 25.0), (35.0, 25.0), 140.0), 300.0),
            ("tapered_box", frustum_box((40.0, 30.0), (24.0, 18.0), 140.0), 250.0)]
    for name, mesh, mass in objs:
        mesh = to_up_axis(centre_vertically(mesh))
        write_off("objects/%s.off" % name, mesh)
        write_body_xml("objects/%s.xml" % name, name + ".off", "wood", mass, cog=(0.0, 0.0, 0.0))


def main():
    print("writing into %s" % ROOT)
    generate_barrett()
    generate_human()
    generate_objects()


if __name__ == "__main__":
    main()
