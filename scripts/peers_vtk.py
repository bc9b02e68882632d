#!/usr/bin/python3
"""Renders a voltra scene with VTK's volume mappers, times them, and writes their images
and peers.json for `voltra study --peers` (which measures each image against the study's
converged reference, exactly as it measures voltra's own images).

usage (needs an X display for VTK's OpenGL window; xvfb-run provides one on llvmpipe):
  xvfb-run -a -s "-screen 0 640x480x24" /usr/bin/python3 scripts/peers_vtk.py \
      SCENE.json -o DIR [--mapper gpu,fixed] [--steps 2,1,0.5] [--frames 5] [--passes 1] [--convention voltra|vtk]

Debian's python3-vtk9 (VTK 9.1) has only its X11 window, no EGL or OSMesa one, so it
renders offscreen inside an X server (Xvfb) through Mesa's llvmpipe.

Conventions. voltra samples voxel i at i + 1/2 in a box [0, n] and clamps to the border
value outside the outermost centres; VTK puts voxel centres at integer coordinates and its
box is [0, n - 1]. With --convention voltra (the default) VTK is given the volume padded by
one replicated voxel on each side, with its origin at -1/2 (so VTK's voxel centres land on
voltra's) and cropped to voltra's box [0, n]: VTK then integrates the same function over
the same interval as the reference, and what remains are its own approximations (8-bit
textures and output, its gradients and Phong model, its sample placement). With
--convention vtk it gets the volume as is, shifted by 1/2 so the centres still align,
which leaves out the outer half voxel that voltra's box holds.

Only Debian's /usr/bin/python3 with python3-vtk9 and python3-numpy; no test needs it.
"""
import argparse
import json
import os
import statistics
import sys
import time

import numpy as np

try:
    import vtk
    from vtk.util import numpy_support
except ImportError:
    sys.exit("peers_vtk.py: needs python3-vtk9 (apt-get install python3-vtk9)")


def load_average():
    """The 1-minute load average: timings on a shared machine need it beside them."""
    with open("/proc/loadavg") as f:
        return float(f.read().split()[0])


def load_scene(path):
    with open(path) as f:
        scene = json.load(f)
    volume = scene["volume"]
    if "file" not in volume:
        sys.exit("peers_vtk.py: the scene's volume must be a raw file")
    raw = volume["file"]
    if not os.path.isabs(raw):
        raw = os.path.join(os.path.dirname(os.path.abspath(path)), raw)
    dims = volume["dims"]
    dtype = {"uint8": np.uint8, "uint16": np.uint16, "int16": np.int16, "float32": np.float32}[volume.get("type", "float32")]
    data = np.fromfile(raw, dtype=dtype, count=dims[0] * dims[1] * dims[2]).reshape(dims[2], dims[1], dims[0])
    if volume.get("spacing", [1, 1, 1]) != [1, 1, 1] or volume.get("origin", [0, 0, 0]) != [0, 0, 0]:
        sys.exit("peers_vtk.py: only spacing 1 and origin 0 are supported")
    return scene, data


def image_data(volume, convention):
    """vtkImageData whose voxel centres sit at voltra's world positions i + 1/2."""
    if convention == "voltra":
        volume = np.pad(volume, 1, mode="edge")
        origin = -0.5
    else:
        origin = 0.5
    nz, ny, nx = volume.shape
    image = vtk.vtkImageData()
    image.SetDimensions(nx, ny, nz)
    image.SetOrigin(origin, origin, origin)
    image.SetSpacing(1.0, 1.0, 1.0)
    array = numpy_support.numpy_to_vtk(np.ascontiguousarray(volume).ravel(), deep=True)
    array.SetName("scalars")
    image.GetPointData().SetScalars(array)
    return image


def volume_property(scene):
    lo, hi = scene.get("window", [0.0, 255.0])
    opacity = vtk.vtkPiecewiseFunction()
    color = vtk.vtkColorTransferFunction()
    for v, r, g, b, a in scene["transfer_function"]["points"]:
        raw = lo + v * (hi - lo)
        opacity.AddPoint(raw, a)
        color.AddRGBPoint(raw, r, g, b)
    prop = vtk.vtkVolumeProperty()
    prop.SetScalarOpacity(opacity)
    prop.SetColor(color)
    prop.SetScalarOpacityUnitDistance(1.0)  # voltra's opacity is per voxel length
    prop.SetInterpolationTypeToLinear()
    shading = scene.get("shading")
    if shading:
        prop.ShadeOn()
        prop.SetAmbient(shading.get("ka", 0.2))
        prop.SetDiffuse(shading.get("kd", 0.7))
        prop.SetSpecular(shading.get("ks", 0.3))
        prop.SetSpecularPower(shading.get("shininess", 10))
    else:
        prop.ShadeOff()
    return prop


def make_mapper(kind, image, step, n, convention):
    if kind == "gpu":
        mapper = vtk.vtkGPUVolumeRayCastMapper()
        mapper.SetUseJittering(0)
        mapper.SetLockSampleDistanceToInputSpacing(0)
    else:
        mapper = vtk.vtkFixedPointVolumeRayCastMapper()
        mapper.SetImageSampleDistance(1.0)
        mapper.SetAutoAdjustSampleDistances(0)
        mapper.SetInteractiveSampleDistance(step)
    mapper.SetAutoAdjustSampleDistances(0)
    mapper.SetSampleDistance(step)
    mapper.SetBlendModeToComposite()
    mapper.SetInputData(image)
    if convention == "voltra":
        mapper.CroppingOn()
        mapper.SetCroppingRegionPlanes(0.0, n[0], 0.0, n[1], 0.0, n[2])
        mapper.SetCroppingRegionFlagsToSubVolume()
    return mapper


def set_camera(renderer, scene):
    camera_settings = scene["camera"]
    if camera_settings.get("projection") != "orthographic":
        sys.exit("peers_vtk.py: only orthographic scenes are supported")
    camera = renderer.GetActiveCamera()
    camera.ParallelProjectionOn()
    camera.SetPosition(*camera_settings["eye"])
    camera.SetFocalPoint(*camera_settings["target"])
    camera.SetViewUp(*camera_settings.get("up", [0, 1, 0]))
    camera.SetParallelScale(0.5 * camera_settings["ortho_height"])
    renderer.ResetCameraClippingRange()


def render_series(kind, scene, data, steps, frames, passes, convention, out_dir):
    width, height = scene["image"]["width"], scene["image"]["height"]
    background = scene["image"].get("background", [0, 0, 0, 1])
    image = image_data(data, convention)
    n = (data.shape[2], data.shape[1], data.shape[0])
    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(width, height)
    renderer = vtk.vtkRenderer()
    renderer.SetBackground(*[c * background[3] for c in background[:3]])
    window.AddRenderer(renderer)  # VTK adds a headlight (a light at the camera) by default
    volume = vtk.vtkVolume()
    volume.SetProperty(volume_property(scene))
    renderer.AddVolume(volume)
    set_camera(renderer, scene)
    window.Render()
    capabilities = window.ReportCapabilities()
    gl_renderer = next((l.split(":", 1)[1].strip() for l in capabilities.splitlines() if "renderer string" in l), "unknown")
    points = {}
    # Passes over all settings, the smallest median kept: as voltra study --passes, so that
    # a burst of other work on a shared machine spoils one pass, not a point.
    for pass_index in range(passes):
        for step in steps:
            mapper = make_mapper(kind, image, step, n, convention)
            volume.SetMapper(mapper)
            times = []
            for _ in range(frames):
                start = time.perf_counter()
                window.Render()
                window.WaitForCompletion()  # glFinish: the frame is drawn, not just queued
                times.append((time.perf_counter() - start) * 1e3)
            ms = statistics.median(times[1:]) if len(times) > 1 else times[0]
            if pass_index == 0:
                grab = vtk.vtkWindowToImageFilter()
                grab.SetInput(window)
                grab.SetInputBufferTypeToRGB()
                grab.ReadFrontBufferOff()
                grab.Update()
                name = f"vtk-{kind}-{convention}-step{step:g}.png"
                writer = vtk.vtkPNGWriter()
                writer.SetFileName(os.path.join(out_dir, name))
                writer.SetInputConnection(grab.GetOutputPort())
                writer.Write()
                label = "VTK 9.1 GPU raycaster" if kind == "gpu" else "VTK 9.1 FixedPoint raycaster"
                if convention == "vtk":
                    label += ", VTK's box"
                points[step] = {"renderer": label, "setting": f"sample distance {step:g}", "ms": ms, "frames_ms": times,
                                "pass_median_ms": [ms], "image": name, "measured": True, "convention": convention}
            else:
                point = points[step]
                point["pass_median_ms"].append(ms)
                if ms < point["ms"]:
                    point["ms"], point["frames_ms"] = ms, times
            load = load_average()
            point = points[step]
            point["load_average_1min"] = [min(point.get("load_average_1min", [load])[0], load),
                                          max(point.get("load_average_1min", [load])[-1], load)]
            print(f"{kind} step {step:g} pass {pass_index + 1}/{passes}: {ms:.1f} ms (load {load:.2f})", file=sys.stderr)
    return list(points.values()), gl_renderer


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("scene")
    parser.add_argument("-o", "--output", required=True, help="folder for the images and peers.json")
    parser.add_argument("--mapper", default="gpu,fixed", help="gpu, fixed or both (comma-separated)")
    parser.add_argument("--steps", default="2,1,0.5,0.25,0.125", help="sample distances in voxels")
    parser.add_argument("--frames", type=int, default=5, help="frames per setting; the median leaves out the first")
    parser.add_argument("--passes", type=int, default=1, help="passes over the settings; the smallest median is kept")
    parser.add_argument("--convention", choices=["voltra", "vtk"], default="voltra")
    args = parser.parse_args()
    scene, data = load_scene(args.scene)
    os.makedirs(args.output, exist_ok=True)
    steps = [float(s) for s in args.steps.split(",")]
    all_points = []
    gl = "unknown"
    for kind in args.mapper.split(","):
        if kind not in ("gpu", "fixed"):
            sys.exit(f"peers_vtk.py: unknown mapper '{kind}'")
        points, gl = render_series(kind, scene, data, steps, max(args.frames, 1), max(args.passes, 1), args.convention,
                                   args.output)
        all_points += points
    result = {
        "source": "scripts/peers_vtk.py",
        "vtk": vtk.vtkVersion.GetVTKVersion(),
        "opengl_renderer": gl,
        "timing": "wall clock of vtkRenderWindow::Render + WaitForCompletion (glFinish), median of frames 2..N, "
                  "the smallest over the passes",
        "passes": max(args.passes, 1),
        "convention": args.convention,
        "points": all_points,
    }
    temporary = os.path.join(args.output, ".peers.json.partial")
    with open(temporary, "w") as f:
        json.dump(result, f, indent=2)
    os.replace(temporary, os.path.join(args.output, "peers.json"))


if __name__ == "__main__":
    main()
