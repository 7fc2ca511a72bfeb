# render/: GL runtime (EGL headless context, meshes, textures, programs). Filled in by the render work.
