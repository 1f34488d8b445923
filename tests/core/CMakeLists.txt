foreach(t dsp measures com cop imu simulation conventions quality los stance_checks reference_values)
  swaylab_test(tst_core_${t} tst_${t}.cpp swaylab_core)
endforeach()
swaylab_test(tst_core_bds tst_bds.cpp swaylab_core swaylab_devices)
swaylab_separate_tests(tst_core_bds DATA reproducesPublishedValues reproducesPdsPublishedValues
  zeroPointComAgreesWithPendulumFilter)
swaylab_test(tst_core_quijoux2021 tst_quijoux2021.cpp swaylab_core swaylab_devices)
swaylab_separate_tests(tst_core_quijoux2021 DATA rawPipelineEqualsTheToolbox paperPipelineEqualsTheToolbox)
