# Object proposals: YOLO detectors through OpenCV dnn (Darknet and ONNX), class names and class maps,
# a folder of images to a pre-annotated dataset. Above scene and pipeline (the class-map reader); no Qt.
find_package(OpenCV REQUIRED COMPONENTS core imgproc dnn)
add_library(ogsgg_detect
  darknet_cfg.cpp
  detect_images.cpp
  detector_labels.cpp
  dnn_detector.cpp
  onnx_check.cpp
  yolo_decoder.cpp)
target_link_libraries(ogsgg_detect PUBLIC ogsgg_scene ogsgg_pipeline ogsgg_util opencv_core PRIVATE ogsgg_image opencv_imgproc opencv_dnn)
target_include_directories(ogsgg_detect PUBLIC ${OpenCV_INCLUDE_DIRS})
