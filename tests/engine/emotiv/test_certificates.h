// SPDX-License-Identifier: GPL-3.0-or-later
// Throw-away X.509 material made at test time with the OpenSSL C API: a CA, and a server
// certificate for 127.0.0.1/localhost signed by it.
#pragma once

#include <string>

namespace neurohand::test {

struct TestPki {
    std::string caPem;         ///< the CA certificate (PEM)
    std::string serverCertPem; ///< server certificate, SAN DNS:localhost, IP:127.0.0.1
    std::string serverKeyPem;  ///< its EC P-256 private key (traditional PEM)
};

/// A fresh CA named `caName` and a server certificate signed by it. Throws std::runtime_error
/// when OpenSSL fails (a broken test environment, not a product error).
[[nodiscard]] TestPki makeTestPki(const std::string& caName);

} // namespace neurohand::test
