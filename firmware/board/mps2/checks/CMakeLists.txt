# Board checks, registered with CTest of the cross build:
#   ctest --test-dir build/m4f/firmware/board/mps2
