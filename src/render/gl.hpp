#pragma once

// GL entry points as glvnd's libOpenGL exports them. Included by render's .cpp files only, so
// no other layer (and no Qt header) ever sees these declarations.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>
