# SPDX-License-Identifier: GPL-3.0-or-later
# The icon and the bundled models (see docs/models/default.md):
# - models/default: the decoder that is best between runs under protocol e on S001 R03/R04/R07/R08
#   (minimum distance to the Riemannian mean, re-centred), trained on all four by
#   neurohand-cli train; the station decodes with it until a patient is calibrated;
# - models/cae: the published method's CAE + Real AdaBoost, trained by neurohand-train on S001
#   R03 and R07 (`--bundle .../models/cae` selects it).
install(FILES neurohand.svg DESTINATION share/icons/hicolor/scalable/apps COMPONENT gui)
install(FILES
            models/default/features.xml
            models/default/classifier.xml
            models/default/preprocess.json
            models/default/model.json
        DESTINATION share/neurohand/models/default COMPONENT model)
install(FILES
            models/cae/encoder.onnx
            models/cae/encoder_fp16.onnx
            models/cae/classifier.xml
            models/cae/preprocess.json
            models/cae/model.json
        DESTINATION share/neurohand/models/cae COMPONENT model)
