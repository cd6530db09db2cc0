// A quoted library header is still that library: with FORBID=imgui the check must reject this.
#include "imgui.h"
