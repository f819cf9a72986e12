// The sections of a scene file other than its lists of entries: "film", "camera", "render" and
// "output", each parsed through its table (parse_<section>.cpp) into the LoadedScene's settings.
// `section` may be absent from the file: then every key takes its default.
#pragma once

#include <optional>
#include <string>

#include "scene/loader.h"
#include "scene/params.h"

namespace penumbra {

void parseFilm(Params& film, FilmSettings& out);
void parseCamera(Params& camera, CameraDesc& out);
void parseRender(Params& render, RenderSettings& out);
// sceneStem: the scene file's name without folder and extension, for the default output path.
// `render`: the render section, already read (render.target_error refuses the compositing AOVs).
void parseOutput(Params& output, OutputSettings& out, const std::string& sceneStem, const RenderSettings& render);

}  // namespace penumbra
