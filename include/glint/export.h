#pragma once

// What libglint.so exports: the API alone; everything else in it is hidden.
#define GLINT_API __attribute__((visibility("default")))
