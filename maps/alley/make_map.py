#!/usr/bin/env python3
"""Writes maps/alley/map/map.gml and scenario.xml: the built traffic case of issue 13 (the
paper's figure 5). A 10-floor fire at the end of a one-lane alley (and a doorless one behind
it); the roads within extinguishing range of it (50 m) are the alley's cells, which hold two
brigades each way; sixteen buildings within range of the fire open onto two side streets
outside it. The map folder's config is kobe's without random floors and materials or random ignitions. Brigades that all head for the
nearest road in range of the fire queue in the alley's mouth, out of range, unless told to
stand in those buildings. Every area is built from 10 m grid segments, so neighbours share
their edges exactly. Run: python3 maps/alley/make_map.py (deterministic)."""
import os

HERE = os.path.dirname(os.path.abspath(__file__))
CELL = 10

nodes = {}   # (x, y) -> id
edges = {}   # frozenset of node ids -> (id, start, end)
next_id = [1]


def new_id():
    i = next_id[0]
    next_id[0] += 1
    return i


def node(p):
    if p not in nodes:
        nodes[p] = new_id()
    return nodes[p]


def ring(x0, y0, x1, y1):
    """The rectangle's outline, counter-clockwise, through every 10 m grid point."""
    pts = []
    for x in range(x0, x1, CELL): pts.append((x, y0))
    for y in range(y0, y1, CELL): pts.append((x1, y))
    for x in range(x1, x0, -CELL): pts.append((x, y1))
    for y in range(y1, y0, -CELL): pts.append((x0, y))
    return pts


areas = []   # dict(id, kind, ring, floors, code)
area_of_cell_road = {}


def add_area(kind, x0, y0, x1, y1, floors=1, code=0):
    a = dict(id=None, kind=kind, ring=ring(x0, y0, x1, y1), floors=floors, code=code, doors=set())
    areas.append(a)
    return a


def road(c, r):
    a = add_area('road', c * CELL, r * CELL, (c + 1) * CELL, (r + 1) * CELL)
    area_of_cell_road[(c, r)] = a
    return a


for c in range(0, 30): road(c, 0)            # the main street
for r in range(1, 11): road(9, r)            # the west side street (out of range of the fire)
for r in range(1, 11): road(21, r)           # the east side street
for r in range(1, 6): road(15, r)            # the alley up to the fire
fire = add_area('building', 140, 60, 170, 100, floors=10, code=0)
behind = add_area('building', 140, 100, 170, 120, floors=10, code=0)  # no door: burns behind the fire
fire['doors'].add(((150, 60), (160, 60)))    # onto the alley's last cell
stands = []
for r in range(3, 11):
    w = add_area('building', 100, r * CELL, 140, (r + 1) * CELL, floors=2, code=2)
    w['doors'].add(((100, r * CELL), (100, (r + 1) * CELL)))
    e = add_area('building', 170, r * CELL, 210, (r + 1) * CELL, floors=2, code=2)
    e['doors'].add(((210, r * CELL), (210, (r + 1) * CELL)))
    stands += [w, e]
refuge = add_area('building', 0, 10, 20, 20, floors=1, code=2)
refuge['doors'].add(((0, 10), (10, 10)))
station = add_area('building', 270, 10, 290, 20, floors=1, code=2)
station['doors'].add(((270, 10), (280, 10)))

# Ids: nodes first, then edges, then areas (one id space, as in rcrs maps).
for a in areas:
    for p in a['ring']: node(p)
segments = {}  # frozenset of two points -> list of areas that have it
for a in areas:
    pts = a['ring']
    for i, p in enumerate(pts):
        q = pts[(i + 1) % len(pts)]
        segments.setdefault(frozenset((p, q)), []).append(a)
for s in sorted(segments, key=lambda s: sorted(s)):
    p, q = sorted(s)
    edges[s] = (new_id(), nodes[p], nodes[q])
for a in areas: a['id'] = new_id()


def passable(a, b, seg):
    if a['kind'] == 'road' and b['kind'] == 'road': return True
    bld = a if a['kind'] == 'building' else b
    other = b if bld is a else a
    if other['kind'] != 'road': return False
    return any(frozenset(d) == seg for d in bld['doors'])


out = ['<?xml version="1.0" encoding="UTF-8"?>', '',
       '<rcr:map xmlns:rcr="urn:roborescue:map:gml" xmlns:xlink="http://www.w3.org/1999/xlink" xmlns:gml="http://www.opengis.net/gml">',
       '  <rcr:nodelist>']
for p, i in sorted(nodes.items(), key=lambda kv: kv[1]):
    out.append(f'    <gml:Node gml:id="{i}"><gml:pointProperty><gml:Point><gml:coordinates>{p[0]:.3f},{p[1]:.3f}</gml:coordinates></gml:Point></gml:pointProperty></gml:Node>')
out += ['  </rcr:nodelist>', '  <rcr:edgelist>']
for s, (i, a, b) in sorted(edges.items(), key=lambda kv: kv[1][0]):
    out.append(f'    <gml:Edge gml:id="{i}"><gml:directedNode orientation="-" xlink:href="#{a}"/><gml:directedNode orientation="+" xlink:href="#{b}"/></gml:Edge>')
out.append('  </rcr:edgelist>')


def face(a):
    lines = []
    pts = a['ring']
    for k, p in enumerate(pts):
        q = pts[(k + 1) % len(pts)]
        seg = frozenset((p, q))
        eid, start, _ = edges[seg]
        orient = '+' if nodes[p] == start else '-'
        nb = ''
        for other in segments[seg]:
            if other is not a and passable(a, other, seg):
                nb = f' rcr:neighbour="{other["id"]}"'
        lines.append(f'        <gml:directedEdge orientation="{orient}" xlink:href="#{eid}"{nb}/>')
    return lines


out.append('  <rcr:buildinglist>')
for a in areas:
    if a['kind'] != 'building': continue
    out.append(f'    <rcr:building gml:id="{a["id"]}">')
    out.append(f'      <gml:Face rcr:floors="{a["floors"]}" rcr:buildingcode="{a["code"]}" rcr:importance="1">')
    out += face(a)
    out += ['      </gml:Face>', '    </rcr:building>']
out += ['  </rcr:buildinglist>', '  <rcr:roadlist>']
for a in areas:
    if a['kind'] != 'road': continue
    out.append(f'    <rcr:road gml:id="{a["id"]}">')
    out.append('      <gml:Face>')
    out += face(a)
    out += ['      </gml:Face>', '    </rcr:road>']
out += ['  </rcr:roadlist>', '</rcr:map>', '']
os.makedirs(os.path.join(HERE, 'map'), exist_ok=True)
with open(os.path.join(HERE, 'map', 'map.gml'), 'w') as f: f.write('\n'.join(out))

sc = ['<?xml version="1.0" encoding="UTF-8"?>', '', '<scenario:scenario xmlns:scenario="urn:roborescue:map:scenario">',
      f'  <scenario:refuge scenario:location="{refuge["id"]}"/>',
      f'  <scenario:fire scenario:location="{fire["id"]}"/>',
      f'  <scenario:fire scenario:location="{behind["id"]}"/>',
      f'  <scenario:firestation scenario:location="{station["id"]}"/>']
# 24 brigades on the main street, half from each end, 110-150 m from the alley's mouth.
for c in (1, 2, 3, 4, 26, 27, 28, 29):
    for _ in range(3):
        sc.append(f'  <scenario:firebrigade scenario:location="{area_of_cell_road[(c, 0)]["id"]}"/>')
sc += ['</scenario:scenario>', '']
with open(os.path.join(HERE, 'map', 'scenario.xml'), 'w') as f: f.write('\n'.join(sc))
print(f"alley: {len(nodes)} nodes, {len(edges)} edges, {sum(a['kind'] == 'building' for a in areas)} buildings, "
      f"{sum(a['kind'] == 'road' for a in areas)} roads; fire in {fire['id']}, stands {[s['id'] for s in stands]}")
