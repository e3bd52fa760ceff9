#!/usr/bin/env python3
"""One-off converter: writes the project's COMAN URDF + SRDF from the public model.

Run once by hand (the outputs are committed; this script is kept as the record
of how they were made):

    python3 model/coman/convert_reference.py ../shared/reference/coman model/coman

What it keeps from the upstream xacro output (BSD-3, see LICENSE here):
joints, limits, damping, inertials and every named frame. What it changes:
  * visuals are dropped (the project renders nothing);
  * every collision mesh becomes its capsule fit (capsules/*.capsule), written
    as a cylinder plus two end spheres, the exact capsule shape in primitives
    any URDF tool understands; the feet keep their box;
  * the SRDF keeps the groups, the virtual joint and the disabled collision
    pairs, and gains a `home` group_state (the OpenSoT "good initial position").
"""
import math
import os
import sys
import xml.etree.ElementTree as ET


def fmt(v):
    return ' '.join('%.10g' % x for x in v)


def rpy_to_matrix(r, p, y):
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return [[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr]]


def read_capsules(folder):
    """(mesh basename, scale string) -> (radius, length, xyz, rpy)."""
    fits = {}
    for name in os.listdir(folder):
        if not name.endswith('.capsule'):
            continue
        base = name[:-len('.capsule')]
        root = ET.parse(os.path.join(folder, name)).getroot()
        for link in root.findall('link'):
            sx, sy, sz = (float(s) for s in link.get('name').split('_'))
            col = link.find('collision')
            o = col.find('origin')
            cyl = col.find('geometry/cylinder')
            fits[(base, (round(sx, 6), round(sy, 6), round(sz, 6)))] = (
                float(cyl.get('radius')), float(cyl.get('length')),
                [float(s) for s in o.get('xyz').split()], [float(s) for s in o.get('rpy').split()])
    return fits


def capsule_elements(radius, length, xyz, rpy):
    """A capsule as cylinder + two spheres at the ends of its axis (local z)."""
    R = rpy_to_matrix(*rpy)
    axis = [R[i][2] for i in range(3)]
    out = []
    cyl = ET.Element('collision', name='capsule_cylinder')
    ET.SubElement(cyl, 'origin', xyz=fmt(xyz), rpy=fmt(rpy))
    ET.SubElement(ET.SubElement(cyl, 'geometry'), 'cylinder', radius='%.10g' % radius, length='%.10g' % length)
    out.append(cyl)
    for end, sign in (('a', 1.0), ('b', -1.0)):
        c = [xyz[i] + sign * 0.5 * length * axis[i] for i in range(3)]
        sph = ET.Element('collision', name='capsule_end_' + end)
        ET.SubElement(sph, 'origin', xyz=fmt(c), rpy='0 0 0')
        ET.SubElement(ET.SubElement(sph, 'geometry'), 'sphere', radius='%.10g' % radius)
        out.append(sph)
    return out


def convert_urdf(src, capsule_dir, dst):
    fits = read_capsules(capsule_dir)
    root = ET.parse(src).getroot()
    robot = ET.Element('robot', name='coman')
    robot.append(ET.Comment(
        ' COMAN humanoid (IIT), floating base. Written by model/coman/convert_reference.py from\n'
        '     the BSD-3 upstream model (see LICENSE beside this file); collision meshes replaced by\n'
        '     their capsule fits, visuals dropped. Velocity and effort limits are the upstream\n'
        '     placeholders (50 Nm, 5 Nm forearm/wrist; 4 rad/s). '))
    for el in root:
        if el.tag == 'link':
            link = ET.SubElement(robot, 'link', name=el.get('name'))
            inertial = el.find('inertial')
            if inertial is not None:
                link.append(inertial)
            for col in el.findall('collision'):
                g = col.find('geometry')[0]
                if g.tag == 'mesh':
                    base = os.path.basename(g.get('filename'))[:-4]
                    scale = tuple(round(float(s), 6) for s in g.get('scale', '1 1 1').split())
                    radius, length, xyz, rpy = fits[(base, scale)]
                    link.extend(capsule_elements(radius, length, xyz, rpy))
                else:
                    col.attrib.pop('name', None)
                    link.append(col)
        elif el.tag == 'joint':
            robot.append(el)
    ET.indent(robot, space='  ')
    ET.ElementTree(robot).write(dst, xml_declaration=True, encoding='utf-8')


HOME = {  # OpenSoT tests' "good initial position" (deg)
    'RHipSag': -25, 'RKneeSag': 50, 'RAnkSag': -25,
    'LHipSag': -25, 'LKneeSag': 50, 'LAnkSag': -25,
    'LShSag': 20, 'LShLat': 20, 'LShYaw': -15, 'LElbj': -80,
    'RShSag': 20, 'RShLat': -20, 'RShYaw': 15, 'RElbj': -80,
}


def convert_srdf(src, urdf_dst, dst):
    root = ET.parse(src).getroot()
    robot = ET.Element('robot', name='coman')
    robot.append(ET.Comment(' Semantic description of COMAN; groups and collision filter from the BSD-3 upstream model. '))
    for el in root:
        if el.tag in ('group', 'virtual_joint', 'end_effector', 'disable_collisions', 'passive_joint'):
            robot.append(el)
    joints = [j.get('name') for j in ET.parse(urdf_dst).getroot().findall('joint') if j.get('type') == 'revolute']
    state = ET.SubElement(robot, 'group_state', name='home', group='chains')
    for j in joints:
        ET.SubElement(state, 'joint', name=j, value='%.10g' % math.radians(HOME.get(j, 0)))
    ET.indent(robot, space='  ')
    ET.ElementTree(robot).write(dst, xml_declaration=True, encoding='utf-8')


def main():
    if len(sys.argv) != 3:
        sys.exit('usage: convert_reference.py REFERENCE_COMAN_DIR OUT_DIR')
    ref, out = sys.argv[1], sys.argv[2]
    urdf = os.path.join(out, 'coman.urdf')
    convert_urdf(os.path.join(ref, 'coman_floating_base.urdf'), os.path.join(ref, 'capsules'), urdf)
    convert_srdf(os.path.join(ref, 'coman_floating_base.srdf'), urdf, os.path.join(out, 'coman.srdf'))


if __name__ == '__main__':
    main()
