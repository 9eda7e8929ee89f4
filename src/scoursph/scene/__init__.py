"""Scene files: schema, validation, geometry shapes and particle lattices."""
from .scene import Material, Scene, SceneError, load_scene, scene_from_dict, settings_of

__all__ = ["Material", "Scene", "SceneError", "load_scene", "scene_from_dict", "settings_of"]
