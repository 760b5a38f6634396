# Describes an Exodus II file as JSON, read by a reader hexref did not write: VTK's vtkExodusIIReader (python3-vtk9)
# with argv[2] == "vtk", or meshio (python3-meshio) with "meshio". Used by exodus_test.cpp.
import json
import sys
import warnings

warnings.simplefilter("ignore")


def describe_vtk(path):
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy

    r = vtk.vtkExodusIIReader()
    r.SetFileName(path)
    r.UpdateInformation()
    r.GenerateGlobalElementIdArrayOn()
    r.GenerateGlobalNodeIdArrayOn()
    for t in (r.SIDE_SET, r.NODE_SET):
        for i in range(r.GetNumberOfObjects(t)):
            r.SetObjectStatus(t, i, 1)
    r.SetAllArrayStatus(r.ELEM_BLOCK, 1)
    r.Update()
    out = r.GetOutput()
    groups = {out.GetMetaData(i).Get(vtk.vtkCompositeDataSet.NAME()): out.GetBlock(i) for i in range(out.GetNumberOfBlocks())}

    def children(group):
        g = groups[group]
        for j in range(g.GetNumberOfBlocks()):
            yield g.GetMetaData(j).Get(vtk.vtkCompositeDataSet.NAME()), g.GetBlock(j)

    def cells(ds):  # each cell as its points' Exodus node ids (1-based)
        ids = vtk_to_numpy(ds.GetPointData().GetArray("GlobalNodeId"))
        result = []
        for c in range(ds.GetNumberOfCells()):
            cell = ds.GetCell(c)
            result.append([int(ids[cell.GetPointId(k)]) for k in range(cell.GetNumberOfPoints())])
        return result

    d = {"blocks": {}, "side_sets": {}, "node_sets": {}, "points": {}}
    for name, ds in children("Element Blocks"):
        ids = vtk_to_numpy(ds.GetPointData().GetArray("GlobalNodeId"))
        pts = vtk_to_numpy(ds.GetPoints().GetData())
        for i, p in zip(ids, pts):
            d["points"][str(int(i))] = [float(x) for x in p]
        level = ds.GetCellData().GetArray("level")
        d["blocks"][name] = {
            "cell_types": sorted({ds.GetCellType(c) for c in range(ds.GetNumberOfCells())}),
            "elements": [int(x) for x in vtk_to_numpy(ds.GetCellData().GetArray("GlobalElementId"))],
            "connectivity": cells(ds),
            "level": [float(x) for x in vtk_to_numpy(level)] if level else [],
        }
    for name, ds in children("Side Sets"):
        d["side_sets"][name] = {
            # the element's number-map id - 1, and the side as a vtkHexahedron face (0: x-min ... 5: z-max)
            "element": [int(x) for x in vtk_to_numpy(ds.GetCellData().GetArray("SourceElementId"))],
            "side": [int(x) for x in vtk_to_numpy(ds.GetCellData().GetArray("SourceElementSide"))],
            "quads": cells(ds),
        }
    for name, ds in children("Node Sets"):
        d["node_sets"][name] = sorted(int(x) for x in vtk_to_numpy(ds.GetPointData().GetArray("GlobalNodeId")))
    return d


def describe_meshio(path):
    import meshio

    m = meshio.read(path)
    return {
        "points": [[float(x) for x in p] for p in m.points],
        "cells": [[c.type, [[int(v) for v in h] for h in c.data]] for c in m.cells],
        "point_sets": {k: sorted(int(v) for v in s) for k, s in m.point_sets.items()},
        "level": [[float(x) for x in block] for block in m.cell_data.get("level", [])],
    }


describe = describe_vtk if sys.argv[2] == "vtk" else describe_meshio
print("JSON" + json.dumps(describe(sys.argv[1])))
