"""Open an edem run (a directory written with output.vtk: true) in ParaView.

    pvpython tools/paraview/open_run.py RUN_DIR [--state run.pvsm] [--screenshot run.png]
    paraview --script=tools/paraview/open_run.py       (then RUN_DIR from EDEM_RUN)

Elements are disks to scale (sphere glyphs scaled by their radius, coloured by body),
pore-springs are lines (coloured by their normal force), every pair force is a line of
contacts.pvd (coloured by its normal force, compression positive) and the planar walls
are drawn from planar_walls.vtp. --state writes a ParaView state file that opens the same
view again; --screenshot saves the last frame.
"""

import argparse
import os
import sys

from paraview.simple import (GetActiveViewOrCreate, GetAnimationScene, Glyph, PVDReader,
                             Render, ResetCamera, SaveScreenshot, SaveState, Show,
                             XMLPolyDataReader, ColorBy)


def open_run(run, state=None, screenshot=None):
    vtk = os.path.join(run, "vtk")
    frames = PVDReader(registrationName="elements", FileName=os.path.join(vtk, "frames.pvd"))
    view = GetActiveViewOrCreate("RenderView")
    view.InteractionMode = "2D"
    # Disks: a unit-diameter sphere scaled by 2 x radius.
    disks = Glyph(registrationName="disks", Input=frames, GlyphType="Sphere")
    disks.ScaleArray = ["POINTS", "radius"]
    disks.ScaleFactor = 2.0
    disks.GlyphMode = "All Points"
    shown = Show(disks, view)
    ColorBy(shown, ("POINTS", "body"))
    springs = Show(frames, view)
    springs.SetRepresentationType("Wireframe")
    ColorBy(springs, ("CELLS", "normal_force"))
    contacts_pvd = os.path.join(vtk, "contacts.pvd")
    if os.path.exists(contacts_pvd):
        contacts = PVDReader(registrationName="contacts", FileName=contacts_pvd)
        shown_contacts = Show(contacts, view)
        shown_contacts.LineWidth = 2.0
        ColorBy(shown_contacts, ("CELLS", "normal_force"))
    walls_vtp = os.path.join(vtk, "planar_walls.vtp")
    if os.path.exists(walls_vtp):
        walls = XMLPolyDataReader(registrationName="planar_walls", FileName=[walls_vtp])
        shown_walls = Show(walls, view)
        shown_walls.LineWidth = 4.0
        shown_walls.AmbientColor = shown_walls.DiffuseColor = [0.2, 0.2, 0.2]
    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    scene.AnimationTime = frames.TimestepValues[-1] if frames.TimestepValues else 0
    ResetCamera(view)
    Render(view)
    if state:
        SaveState(state)
    if screenshot:
        SaveScreenshot(screenshot, view, ImageResolution=[1600, 900])


if __name__ == "__main__":
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("run", nargs="?", default=os.environ.get("EDEM_RUN"),
                   help="run directory (default: $EDEM_RUN)")
    p.add_argument("--state", help="also write a ParaView state file")
    p.add_argument("--screenshot", help="also save the last frame as an image")
    args = p.parse_args()
    if not args.run or not os.path.isdir(os.path.join(args.run, "vtk")):
        sys.exit("open_run.py: give a run directory written with output.vtk: true")
    open_run(args.run, args.state, args.screenshot)
