#!/usr/bin/env python3
"""tests/urdf/make_ur10e_urdf.py: writes the UR10e test URDFs of tests/test_urdf.c from the public DH table,
link masses, centres of mass and inertias that cases/robots.yaml gives the UR10e (UR's DH page via the
UniversalRobots ROS 2 description; the values are repeated below, and test_urdf.c checks that the URDF
robots agree with robots.yaml's DH robot to 1e-9, so a difference would fail the test).

    python3 tests/urdf/make_ur10e_urdf.py tests/urdf

ur10e.urdf: one URDF link per DH link. The link frame of joint i is the DH frame i-1 turned by the joint
(phys_arm_from_dh's convention): joint i's origin in link i-1 is Tz(d) Tx(a) Rx(alpha) of DH row i-1, and
the centre of mass and inertia of DH frame i are carried into link i's frame by the same transform of row
i. A massive base (base_link_inertia) is fixed to base_link, and flange and tool0 are massless frames on
link 6 ("flange" is DH frame 6).

ur10e_split.urdf: the same robot written differently, to exercise what a real description does: every link
frame is turned by an arbitrary rotation, so no joint axis is z (the joints' origins, the child inertias and
the next origins are turned to match); links 2, 4 and 6 are each split in two parts joined by a fixed joint
(and link 6 once more through a prismatic "finger" off the chain, held at 0), with masses, centres of mass
and inertias chosen so that the parts combine exactly into the original link; link 3's inertia is given in
a rotated inertial frame; joint 6 is continuous. Nothing but plain Python (no numpy)."""
import math
import sys

DH_D = [0.1807, 0, 0, 0.17415, 0.11985, 0.11655]
DH_A = [0, -0.6127, -0.57155, 0, 0, 0]
DH_ALPHA = [math.pi / 2, 0, 0, math.pi / 2, -math.pi / 2, 0]
MASSES = [7.369, 13.051, 3.989, 2.1, 1.98, 0.615]
COMS = [[0.021, 0, 0.027], [0.38, 0, 0.158], [0.24, 0, 0.068], [0, 0.007, 0.018], [0, 0.007, 0.018],
        [0, 0, -0.026]]
# xx, yy, zz, xy, xz, yz in DH frame i axes
INERTIAS = [[0.03408, 0.03529, 0.02156, 0.00002, -0.00425, 0.00008],
            [0.02814, 0.77068, 0.76943, 0.00005, -0.01561, 0.00002],
            [0.01014, 0.30928, 0.30646, 0.00008, 0.00916, 0],
            [0.00296, 0.00222, 0.00258, -0.00001, 0, -0.00024],
            [0.00296, 0.00222, 0.00258, -0.00001, 0, -0.00024],
            [0.00040, 0.00041, 0.00034, 0, 0, 0]]
LIMIT = 2 * math.pi


def mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def vec(a, v):
    return [sum(a[i][k] * v[k] for k in range(3)) for i in range(3)]


def tr(a):
    return [[a[j][i] for j in range(3)] for i in range(3)]


def rx(t):
    c, s = math.cos(t), math.sin(t)
    return [[1, 0, 0], [0, c, -s], [0, s, c]]


def ry(t):
    c, s = math.cos(t), math.sin(t)
    return [[c, 0, s], [0, 1, 0], [-s, 0, c]]


def rz(t):
    c, s = math.cos(t), math.sin(t)
    return [[c, -s, 0], [s, c, 0], [0, 0, 1]]


def rpy_matrix(rpy):
    return mul(mul(rz(rpy[2]), ry(rpy[1])), rx(rpy[0]))


def matrix_rpy(r):
    """roll, pitch, yaw with r = Rz(yaw) Ry(pitch) Rx(roll)"""
    return [math.atan2(r[2][1], r[2][2]), math.atan2(-r[2][0], math.hypot(r[0][0], r[1][0])),
            math.atan2(r[1][0], r[0][0])]


def tensor(t):
    return [[t[0], t[3], t[4]], [t[3], t[1], t[5]], [t[4], t[5], t[2]]]


def untensor(m):
    return [m[0][0], m[1][1], m[2][2], 0.5 * (m[0][1] + m[1][0]), 0.5 * (m[0][2] + m[2][0]), 0.5 * (m[1][2] + m[2][1])]


def turn_tensor(r, t):
    """the tensor t (child axes) in parent axes: r t r^T"""
    return untensor(mul(mul(r, tensor(t)), tr(r)))


def point_tensor(m, d):
    dd = sum(x * x for x in d)
    return [m * (dd - d[0] ** 2), m * (dd - d[1] ** 2), m * (dd - d[2] ** 2), -m * d[0] * d[1], -m * d[0] * d[2],
            -m * d[1] * d[2]]


class Frame:
    def __init__(self, r=None, p=None):
        self.r = r or [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
        self.p = p or [0, 0, 0]

    def compose(self, other):
        return Frame(mul(self.r, other.r), [a + b for a, b in zip(vec(self.r, other.p), self.p)])

    def inverse(self):
        rt = tr(self.r)
        return Frame(rt, [-x for x in vec(rt, self.p)])

    def point(self, p):
        return [a + b for a, b in zip(vec(self.r, p), self.p)]


def dh_post(i):
    """DH frame i in link frame i: Tz(d) Tx(a) Rx(alpha)"""
    return Frame(rx(DH_ALPHA[i]), [DH_A[i], 0, DH_D[i]])


def num(x):
    return repr(float(x)) if x != 0 else "0"


def nums(v):
    return " ".join(num(x) for x in v)


def origin(f):
    return '<origin xyz="%s" rpy="%s"/>' % (nums(f.p), nums(matrix_rpy(f.r)))


def link_xml(name, parts):
    """parts: list of (mass, com, inertia, inertial frame rotation or None); more than one part is not URDF,
    so only one is allowed"""
    if not parts:
        return '  <link name="%s"/>\n' % name
    (m, c, t, rot), = parts
    rpy = matrix_rpy(rot) if rot else [0, 0, 0]
    inertial = t if not rot else turn_tensor(tr(rot), t)
    return ('  <link name="%s">\n    <inertial>\n      <origin xyz="%s" rpy="%s"/>\n      <mass value="%s"/>\n'
            '      <inertia ixx="%s" iyy="%s" izz="%s" ixy="%s" ixz="%s" iyz="%s"/>\n    </inertial>\n  </link>\n'
            % (name, nums(c), nums(rpy), num(m), *[num(x) for x in inertial]))


def joint_xml(name, kind, parent, child, frame, axis=(0, 0, 1), extra=""):
    limit = '\n    <limit lower="%s" upper="%s" effort="330" velocity="2.09"/>' % (num(-LIMIT), num(LIMIT)) \
        if kind in ("revolute", "prismatic") else ""
    ax = '\n    <axis xyz="%s"/>' % nums(axis) if kind != "fixed" else ""
    return ('  <joint name="%s" type="%s">\n    <parent link="%s"/>\n    <child link="%s"/>\n    %s%s%s%s\n  </joint>\n'
            % (name, kind, parent, child, origin(frame), ax, limit, extra))


def links_in_link_frames():
    """each DH link's mass, centre of mass and inertia in its URDF link frame"""
    out = []
    for i in range(6):
        post = dh_post(i)
        out.append((MASSES[i], post.point(COMS[i]), turn_tensor(post.r, INERTIAS[i])))
    return out


HEADER = ("<?xml version=\"1.0\"?>\n<!-- %s: written by tests/urdf/make_ur10e_urdf.py from the UR10e's public DH "
          "parameters, link masses, centres of mass and inertias as cases/robots.yaml gives them (UR's DH page via "
          "UniversalRobots/Universal_Robots_ROS2_Description config/ur10e/*.yaml). Test data: do not edit by hand. -->\n"
          "<robot name=\"%s\">\n")


def plain():
    xml = HEADER % ("ur10e.urdf", "ur10e_test")
    xml += '  <link name="base_link"/>\n'
    xml += link_xml("base_link_inertia", [(4.0, [0, 0, 0.05], [0.0061, 0.0061, 0.0112, 0, 0, 0], None)])
    xml += joint_xml("base_link-base_link_inertia", "fixed", "base_link", "base_link_inertia", Frame(rz(math.pi)))
    parent = "base_link"
    for i, (m, c, t) in enumerate(links_in_link_frames()):
        name = "link%d" % (i + 1)
        xml += link_xml(name, [(m, c, t, None)])
        frame = dh_post(i - 1) if i > 0 else Frame()
        xml += joint_xml("joint%d" % (i + 1), "revolute", parent, name, frame)
        parent = name
    xml += '  <link name="flange"/>\n  <link name="tool0"/>\n'
    xml += joint_xml("link6-flange", "fixed", "link6", "flange", dh_post(5))
    xml += joint_xml("flange-tool0", "fixed", "flange", "tool0", Frame(rpy_matrix([0.3, -0.2, 1.1]), [0, 0, 0.01]))
    return xml + "</robot>\n"


# Arbitrary turns of each link frame (no joint axis stays z) and the fixed joints that split links.
TURNS = [[0.3, 0.7, -1.2], [1.9, -0.4, 0.25], [-2.5, 1.1, 0.8], [0.6, 0.6, 0.6], [math.pi, 0.2, -0.9],
         [-0.7, -1.3, 2.2]]
SPLITS = {1: Frame(rpy_matrix([0.4, -0.3, 1.0]), [0.2, 0.01, 0.12]),
          3: Frame(rpy_matrix([-1.0, 0.5, 0.0]), [0.0, 0.02, 0.0]),
          5: Frame(rpy_matrix([0.0, 0.0, 2.0]), [0.0, 0.0, -0.01])}
INERTIAL_TURN = {2: rpy_matrix([0.2, 0.9, -0.6])}


def split(m, c, t, share, d):
    """two parts of (m, c, t): the first `share` of the mass with its centre of mass at c + d, which
    combine into the original exactly (the second part's tensor takes the parallel-axis terms)"""
    ma, mb = share * m, (1 - share) * m
    ca = [x + y for x, y in zip(c, d)]
    db = [-share / (1 - share) * x for x in d]
    cb = [x + y for x, y in zip(c, db)]
    ta = [share * x for x in t]
    pa, pb = point_tensor(ma, d), point_tensor(mb, db)
    tb = [(1 - share) * x - y - z for x, y, z in zip(t, pa, pb)]
    return (ma, ca, ta), (mb, cb, tb)


def in_frame(f, part):
    """a part (mass, com, tensor) given in frame f's parent, expressed in f"""
    m, c, t = part
    inv = f.inverse()
    return m, inv.point(c), turn_tensor(inv.r, t)


def split_xml(i, name, m, c, t):
    """link `name` holding part of link i, and the links and joints holding the rest"""
    if i not in SPLITS:
        return link_xml(name, [(m, c, t, INERTIAL_TURN.get(i))])
    (ma, ca, ta), rest = split(m, c, t, 0.4, [0.002, -0.001, 0.0015])
    xml = link_xml(name, [(ma, ca, ta, None)])
    if i == 5:  # a finger on a prismatic joint off the chain, held at 0, carries a third of the rest
        (mb, cb, tb), finger = split(*rest, 0.5, [0.0, 0.001, -0.002])
        fm, fc, ft = in_frame(SPLITS[i], finger)
        xml += link_xml(name + "_finger", [(fm, fc, ft, None)])
        xml += joint_xml(name + "_finger_joint", "prismatic", name, name + "_finger", SPLITS[i], (0, 1, 0))
        xml += joint_xml(name + "_finger2_joint", "prismatic", name, name + "_finger2", SPLITS[i], (0, -1, 0),
                         '\n    <mimic joint="%s_finger_joint"/>' % name)
        xml += '  <link name="%s_finger2"/>\n' % name
        rest = (mb, cb, tb)
    bm, bc, bt = in_frame(SPLITS[i], rest)
    xml += link_xml(name + "_part", [(bm, bc, bt, None)])
    xml += joint_xml(name + "_split", "fixed", name, name + "_part", SPLITS[i])
    return xml


def turned():
    xml = HEADER % ("ur10e_split.urdf", "ur10e_split_test")
    xml += '  <link name="base_link"/>\n'
    previous_turn = Frame()
    parent = "base_link"
    for i, (m, c, t) in enumerate(links_in_link_frames()):
        name = "link%d" % (i + 1)
        s = Frame(rpy_matrix(TURNS[i]))
        joint_origin = (dh_post(i - 1) if i > 0 else Frame())
        frame = previous_turn.inverse().compose(joint_origin).compose(s)  # the origin in the turned parent
        axis = vec(tr(s.r), [0, 0, 1])
        inv = s.inverse()
        xml += split_xml(i, name, m, inv.point(c), turn_tensor(inv.r, t))
        xml += joint_xml("joint%d" % (i + 1), "continuous" if i == 5 else "revolute", parent, name, frame, axis)
        parent, previous_turn = name, s
    xml += '  <link name="flange"/>\n'
    xml += joint_xml("link6-flange", "fixed", "link6", "flange", previous_turn.inverse().compose(dh_post(5)))
    return xml + "</robot>\n"


def main():
    folder = sys.argv[1] if len(sys.argv) > 1 else "."
    for name, text in (("ur10e.urdf", plain()), ("ur10e_split.urdf", turned())):
        with open("%s/%s" % (folder, name), "w") as f:
            f.write(text)


if __name__ == "__main__":
    main()
