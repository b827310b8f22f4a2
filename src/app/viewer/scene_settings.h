// The settings that a key toggles and the panel sets (panel_model.h), each set in one place and
// said in the one line its key has always printed: the console reads the same whichever set it.
#pragma once

#include "phonglab/app/viewer/controller.h"

namespace phonglab::app {

void set_normal_lines(Update& u, bool shown);
void set_normal_mode(Update& u, NormalMode mode);  // the sphere's normals are exact: refused, said why
void set_shading(Update& u, ShadingRate rate);
void set_model(Update& u, LightingModel model);  // refused above fixed-function's shininess limit
void set_shape(Update& u, Shape shape);
void set_ray_cast(Update& u, bool cast);
void set_markers(Update& u, bool shown);
void set_samples(Update& u, int samples);  // one of the counts the context offers
void set_term(Update& u, LightingTerm term);  // at the term's default scale
void set_help(Update& u, bool shown);
void set_panel(Update& u, bool shown);
void select_light(Update& u, int light);  // with the light's orbit, colours and attenuation

}  // namespace phonglab::app
