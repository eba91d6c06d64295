"""glint from Python: load or build a scene, move its camera, render it to NumPy arrays.

    import glint
    s = glint.load("scene.json")
    s.camera.look_at((0, 1, 5), (0, 1, 0))
    img = glint.render(s, integrator="path", spp=64, width=320, height=240)

docs/api.md is the guide.
"""

from . import _glint
from ._glint import Error, Material, Projection

__all__ = ["Error", "Material", "Projection", "Scene", "load", "built_in", "render", "write",
           "version"]

version = _glint.version()

# The layer names of an image's channels, as AOV names ("albedo.R" is albedo's first channel).
_AOV_OF_LAYER = {"albedo": "albedo", "N": "normal", "Z": "depth", "P": "position",
                 "id.object": "object_id", "id.material": "material_id", "variance": "variance"}


class Camera:
    """The camera of one scene: reading or setting an attribute reads or sets the scene's."""

    _FIELDS = ("eye", "target", "up", "projection", "fov_degrees", "ortho_height",
               "aperture_radius", "focus_distance", "near_clip", "far_clip")

    def __init__(self, native):
        object.__setattr__(self, "_native", native)

    def __getattr__(self, name):
        if name not in Camera._FIELDS:
            raise AttributeError(name)
        return getattr(self._native.get_camera(), name)

    def __setattr__(self, name, value):
        if name not in Camera._FIELDS:
            raise AttributeError(f"a camera has no attribute {name!r}")
        values = self._native.get_camera()
        setattr(values, name, value)
        self._native.set_camera(values)

    def look_at(self, eye, target, up=(0.0, 1.0, 0.0)):
        values = self._native.get_camera()
        values.eye, values.target, values.up = tuple(eye), tuple(target), tuple(up)
        self._native.set_camera(values)
        return self

    def __repr__(self):
        return "Camera(" + ", ".join(f"{f}={getattr(self, f)!r}" for f in Camera._FIELDS) + ")"


class Scene:
    """A scene: glint.load(path), glint.built_in() or Scene() (empty, to build)."""

    def __init__(self, native=None):
        self._native = native if native is not None else _glint.NativeScene()

    @property
    def camera(self):
        return Camera(self._native)

    @property
    def warnings(self):
        return list(self._native.warnings)

    @property
    def materials(self):
        return [self._native.material(i) for i in range(self._native.material_count)]

    def set_material(self, index, material):
        self._native.set_material(index, material)

    def add_material(self, material=None, **values):
        m = material if material is not None else Material()
        for key, value in values.items():
            if not hasattr(m, key):
                raise TypeError(f"a material has no attribute {key!r}")
            setattr(m, key, value)
        return self._native.add_material(m)

    def add_mesh(self, positions, indices, material=0, normals=None, uvs=None):
        """positions N×3, indices M×3 (counter-clockwise front), normals N×3, uvs N×2."""
        return self._native.add_mesh(positions, indices, material, normals, uvs)

    def add_point_light(self, position, color=(1.0, 1.0, 1.0), intensity=1.0):
        self._native.add_point_light(tuple(position), tuple(color), float(intensity))

    @property
    def object_count(self):
        return self._native.object_count

    def set_background(self, radiance):
        self._native.set_background(tuple(radiance))

    def copy(self):
        return Scene(self._native.copy())


def load(path):
    """A scene file: glint JSON, glTF/GLB, OBJ, PLY or pbrt-v4. Raises glint.Error."""
    return Scene(_glint.NativeScene.load(str(path)))


def built_in():
    return Scene(_glint.NativeScene.built_in())


def _option_text(value):
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (list, tuple)):
        return ",".join(str(v) for v in value)
    return str(value)


def render(scene, integrator=None, spp=None, width=None, height=None, seed=None, aov=None,
           crop=None, threads=0, progress=None, options=None):
    """Renders `scene` and returns its image as a float32 NumPy array, H×W×3, row 0 at the top.

    With aov (["albedo", "normal", ...]) it returns a dict of arrays: "color" and one per AOV,
    views of one H×W×C array. Keywords and `options` (a dict of the scene format's render keys,
    such as {"max_depth": 4, "mlt/sigma": 0.02}) override the scene file's render settings.
    progress(done) is called with the share done; Ctrl-C cancels the render and raises
    KeyboardInterrupt. The GIL is released while glint renders.
    """
    values = {}
    for key, value in (options or {}).items():
        values[key] = _option_text(value)
    for key, value in (("integrator", integrator), ("spp", spp), ("width", width),
                       ("height", height), ("seed", seed), ("aov", aov), ("crop", crop)):
        if value is not None:
            values[key] = _option_text(value)
    pixels, channels, _complete, _done = _glint.render(scene._native, values, threads, progress)
    if not aov:
        return pixels
    layers = {"color": pixels[..., 0:3]}
    c = 3
    while c < len(channels):
        layer = channels[c].rsplit(".", 1)[0] if "." in channels[c] else channels[c]
        if channels[c].startswith("id."):
            layer = channels[c]
        end = c + 1
        while end < len(channels) and not channels[c].startswith("id.") and \
                "." in channels[end] and channels[end].rsplit(".", 1)[0] == layer:
            end += 1
        block = pixels[..., c:end]
        layers[_AOV_OF_LAYER.get(layer, layer)] = block[..., 0] if end - c == 1 else block
        c = end
    return layers


def write(path, pixels, exposure=0.0):
    """An H×W×3 linear image to .exr, .pfm or .png (sRGB, exposed by `exposure` stops)."""
    _glint.write(str(path), pixels, exposure)
