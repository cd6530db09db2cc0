// A GL loader is OpenGL.
#include "epoxy/gl.h"
