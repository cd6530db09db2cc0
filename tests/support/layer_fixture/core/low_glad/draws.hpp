// A GL loader is OpenGL.
#include <glad/gl.h>
