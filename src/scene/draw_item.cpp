#include "scene/draw_item.hpp"
