# Models authored here. The human URDFs are outputs of ergolift-human, committed so that
# they can be read and reviewed; a test regenerates them and compares byte for byte.

# The default scenario's kernels, generated at build time.
ergolift_generate(NAME paper SCENARIO ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/paper.yaml CONTROLLER)
