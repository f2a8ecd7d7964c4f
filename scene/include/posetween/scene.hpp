#pragma once
// posetween's scene library (target posetween::scene): the whole job of
// tween_cli as calls. Link posetween::scene (find_package(posetween
// REQUIRED COMPONENTS scene)); the header-only maths needs none of it.
//
//   job.hpp     the whole job: job -> run -> report, with events
//   plan.hpp    the motion plan of meshes already in memory
//   read.hpp    one pose file read into a scene (read_scene)
//   match.hpp   vertex correspondence by geometry, for meshes in memory
//   options.hpp tween_cli's option values parsed from text and named
//   types.hpp   meshes, parts, scenes
//   viewer.hpp  the HTML page that plays an animated GLB (-o anim.html)
//   errors.hpp  the family of failures, with their exit statuses
//   interrupts.hpp  SIGINT/SIGTERM for a whole process (what tween_cli uses)

#include <posetween/scene/errors.hpp>
#include <posetween/scene/job.hpp>
#include <posetween/scene/match.hpp>
#include <posetween/scene/options.hpp>
#include <posetween/scene/plan.hpp>
#include <posetween/scene/read.hpp>
#include <posetween/scene/types.hpp>
#include <posetween/scene/viewer.hpp>
