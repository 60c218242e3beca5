# SPDX-License-Identifier: GPL-3.0-or-later
# The icon and the bundled default model (trained by neurohand-train; see docs/models/default.md).
install(FILES neurohand.svg DESTINATION share/icons/hicolor/scalable/apps COMPONENT gui)
install(FILES
            models/default/encoder.onnx
            models/default/encoder_fp16.onnx
            models/default/classifier.xml
            models/default/preprocess.json
            models/default/model.json
        DESTINATION share/neurohand/models/default COMPONENT model)
