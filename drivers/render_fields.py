"""Render a run's fields with ParaView: the deformed sample at the last frame of OUT/fields.xdmf
coloured by the dissipation density, to a PNG (docs/fields.md).

usage: pvpython drivers/render_fields.py OUT [PNG] [FIELD]
  (on a machine without a display: xvfb-run -a pvpython drivers/render_fields.py OUT)
PNG defaults to OUT/fields.png, FIELD to dissipation (any point field of the body grids:
von_mises_inplane, temperature, viscous_strain, ...).
"""
import os
import sys

from paraview.simple import (ColorBy, GetActiveViewOrCreate, GetAnimationScene,
                             GetColorTransferFunction, Render, ResetCamera, SaveScreenshot, Show,
                             Xdmf3ReaderS)

out = sys.argv[1]
png = sys.argv[2] if len(sys.argv) > 2 else os.path.join(out, "fields.png")
field = sys.argv[3] if len(sys.argv) > 3 else "dissipation"
reader = Xdmf3ReaderS(FileName=[os.path.join(out, "fields.xdmf")])
reader.UpdatePipelineInformation()
times = list(reader.TimestepValues) if reader.TimestepValues else [0.0]
scene = GetAnimationScene()
scene.UpdateAnimationUsingDataTimeSteps()
scene.AnimationTime = times[-1]
view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [1200, 700]
view.OrientationAxesVisibility = 0
view.ViewTime = times[-1]
reader.UpdatePipeline(times[-1])
display = Show(reader, view)
display.ColorArrayName = ["POINTS", field]
ColorBy(display, ("POINTS", field))
lut = GetColorTransferFunction(field)
lut.ApplyPreset("Inferno (matplotlib)", True)
display.RescaleTransferFunctionToDataRange(False, True)
display.SetScalarBarVisibility(view, True)
view.InteractionMode = "2D"
ResetCamera(view)
Render(view)
SaveScreenshot(png, view, ImageResolution=[1200, 700])
print(f"render_fields: {png} ({field} at t = {times[-1]:.6g} us, frame {len(times)} of {len(times)})")
