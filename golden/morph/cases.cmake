# Golden checks of `mmm morph` output: NAME|A|B|T, paths relative to golden/assets. The
# reference is golden/morph/NAME.obj, compared byte for byte: mmm writes floats shortest
# round-trip, so the text is a function of the float bits alone (no locale, no encoder choice).
set(MMM_MORPH_GOLDEN_CASES
  "simple_morph_t025|khronos-morph/SimpleMorph/SimpleMorph_base.obj|khronos-morph/SimpleMorph/SimpleMorph_target0.obj|0.25"
  "animated_cube_t05|khronos-morph/AnimatedMorphCube/AnimatedMorphCube_suv_base.obj|khronos-morph/AnimatedMorphCube/AnimatedMorphCube_suv_target1.obj|0.5"
  "primitives_t075|khronos-morph/MorphPrimitivesTest/MorphPrimitivesTest_base.obj|khronos-morph/MorphPrimitivesTest/MorphPrimitivesTest_target0.obj|0.75"
  "sydney_run_t1over6|md2-irrlicht/sydney_f040_run001.obj|md2-irrlicht/sydney_f041_run002.obj|0.16666667"
)
