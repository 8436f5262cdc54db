"""Reads a Gmsh MSH file with Gmsh's own reader (Debian's python3-gmsh) and
prints, as JSON, each physical group's name with its dimension and the
number of elements of its entities: {"base.top": [2, 812], ...}."""
import json
import sys

import gmsh

gmsh.initialize()
gmsh.option.setNumber("General.Terminal", 0)
gmsh.open(sys.argv[1])
groups = {}
for dim, tag in gmsh.model.getPhysicalGroups():
    count = 0
    for entity in gmsh.model.getEntitiesForPhysicalGroup(dim, tag):
        _, elements, _ = gmsh.model.mesh.getElements(dim, entity)
        count += sum(len(e) for e in elements)
    groups[gmsh.model.getPhysicalName(dim, tag)] = [dim, count]
print(json.dumps(groups, sort_keys=True))
gmsh.finalize()
