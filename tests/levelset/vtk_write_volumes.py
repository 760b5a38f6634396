# Writes one small volume with VTK's own writers in every mode (used by VolumeReaders.FilesWrittenByVtk when
# python3-vtk9 is installed; the test skips otherwise). Usage: python3 vtk_write_volumes.py OUTDIR
import sys, vtk
out = sys.argv[1]
img = vtk.vtkImageData()
img.SetDimensions(5, 4, 3)
img.SetSpacing(0.5, 1.25, 2.0)
img.SetOrigin(-1.0, 2.5, 10.0)
arr = vtk.vtkShortArray()
arr.SetName("density")
n = 5 * 4 * 3
for i in range(n):
    arr.InsertNextValue((i * 37) % 101 * 300 - 15000)
img.GetPointData().SetScalars(arr)
for name, mode, enc, comp in [("ascii", 0, None, False), ("binary", 1, None, False), ("binary-zlib", 1, None, True),
                              ("appended-raw", 2, "raw", False), ("appended-b64", 2, "b64", False),
                              ("appended-raw-zlib", 2, "raw", True)]:
    w = vtk.vtkXMLImageDataWriter()
    w.SetInputData(img)
    w.SetFileName(f"{out}/{name}.vti")
    if mode == 0: w.SetDataModeToAscii()
    elif mode == 1: w.SetDataModeToBinary()
    else:
        w.SetDataModeToAppended()
        if enc == "raw": w.EncodeAppendedDataOff()
        else: w.EncodeAppendedDataOn()
    if comp: w.SetCompressorTypeToZLib()
    else: w.SetCompressorTypeToNone()
    w.Write()
for name, binary in [("legacy-ascii", False), ("legacy-binary", True)]:
    w = vtk.vtkStructuredPointsWriter()
    w.SetInputData(img)
    w.SetFileName(f"{out}/{name}.vtk")
    if binary: w.SetFileTypeToBinary()
    else: w.SetFileTypeToASCII()
    w.Write()
for name, comp in [("meta", False), ("meta-z", True)]:
    w = vtk.vtkMetaImageWriter()
    w.SetInputData(img)
    w.SetFileName(f"{out}/{name}.mhd")
    w.SetCompression(comp)
    w.Write()
