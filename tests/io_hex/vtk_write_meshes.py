# Rewrites one VTU with VTK's own vtkXMLUnstructuredGridWriter in every data mode, header type and compressor
# (used by HexIoVtkWritten.* when python3-vtk9 is installed; the test skips otherwise).
# Usage: python3 vtk_write_meshes.py IN.vtu OUTDIR   -> OUTDIR/<mode>.vtu
import sys, vtk
reader = vtk.vtkXMLUnstructuredGridReader()
reader.SetFileName(sys.argv[1])
reader.Update()
grid = reader.GetOutput()
if grid.GetNumberOfCells() == 0:
    sys.exit("VTK read no cells from " + sys.argv[1])
out = sys.argv[2]

def write(name, setup):
    w = vtk.vtkXMLUnstructuredGridWriter()
    w.SetInputData(grid)
    w.SetFileName(f"{out}/{name}.vtu")
    setup(w)
    if w.Write() != 1:
        sys.exit("VTK could not write " + name)

raw = lambda w: w.EncodeAppendedDataOff()
modes = {
    "default": lambda w: None,  # appended, base64, zlib, UInt32 headers (VTK 9.1)
    "appended-raw": raw,        # what ParaView's "Save Data" writes (its default turns the encoding off)
    "appended-raw-uncompressed": lambda w: (raw(w), w.SetCompressorTypeToNone()),
    "appended-raw-uint64": lambda w: (raw(w), w.SetHeaderTypeToUInt64()),
    "appended-raw-small-blocks": lambda w: (raw(w), w.SetBlockSize(1000)),  # many blocks, a partial last one
    "appended-base64-uncompressed": lambda w: w.SetCompressorTypeToNone(),
    "appended-base64-uint64": lambda w: w.SetHeaderTypeToUInt64(),
    "binary": lambda w: w.SetDataModeToBinary(),
    "binary-uncompressed": lambda w: (w.SetDataModeToBinary(), w.SetCompressorTypeToNone()),
    "binary-uint64": lambda w: (w.SetDataModeToBinary(), w.SetHeaderTypeToUInt64()),
    "binary-small-blocks": lambda w: (w.SetDataModeToBinary(), w.SetBlockSize(1000), w.SetCompressionLevel(9)),
    "ascii": lambda w: w.SetDataModeToAscii(),
    "lz4": lambda w: w.SetCompressorTypeToLZ4(),
    "lzma": lambda w: w.SetCompressorTypeToLZMA(),
}
for name, setup in modes.items():
    write(name, setup)
