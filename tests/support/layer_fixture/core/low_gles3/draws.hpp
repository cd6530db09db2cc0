// OpenGL ES 3 is OpenGL.
#include <GLES3/gl3.h>
