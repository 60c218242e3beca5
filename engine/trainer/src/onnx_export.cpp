// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/trainer/onnx_export.h>

#include <onnx/onnx_pb.h>

#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace neurohand::trainer {

namespace {

// IEEE 754 binary32 → binary16, round to nearest even (values here are small weights).
std::uint16_t toHalf(float value) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &value, sizeof bits);
    const std::uint32_t sign = (bits >> 16U) & 0x8000U;
    const int exponent = static_cast<int>((bits >> 23U) & 0xFFU) - 127 + 15;
    std::uint32_t mantissa = bits & 0x7FFFFFU;
    if (exponent >= 31) {
        return static_cast<std::uint16_t>(sign | 0x7C00U); // overflow → inf
    }
    if (exponent <= 0) {
        if (exponent < -10) {
            return static_cast<std::uint16_t>(sign);
        }
        mantissa |= 0x800000U;
        const auto shift = static_cast<std::uint32_t>(14 - exponent);
        std::uint32_t half = mantissa >> shift;
        const std::uint32_t rest = mantissa & ((1U << shift) - 1U);
        const std::uint32_t halfway = 1U << (shift - 1U);
        if (rest > halfway || (rest == halfway && (half & 1U) != 0U)) {
            ++half;
        }
        return static_cast<std::uint16_t>(sign | half);
    }
    std::uint32_t half = (static_cast<std::uint32_t>(exponent) << 10U) | (mantissa >> 13U);
    const std::uint32_t rest = mantissa & 0x1FFFU;
    if (rest > 0x1000U || (rest == 0x1000U && (half & 1U) != 0U)) {
        ++half; // may carry into the exponent, which is still correct rounding
    }
    return static_cast<std::uint16_t>(sign | half);
}

class GraphWriter {
public:
    GraphWriter(onnx::GraphProto* graph, OnnxPrecision precision)
        : m_graph(graph)
        , m_precision(precision) {}

    // Adds a weight; in FP16 mode it is stored as float16 and cast back to float32 in the graph.
    std::string weight(const std::string& name, const std::vector<std::int64_t>& dims,
                       const float* data) {
        std::int64_t count = 1;
        for (const auto d : dims) {
            count *= d;
        }
        onnx::TensorProto* t = m_graph->add_initializer();
        t->set_name(m_precision == OnnxPrecision::Float16 ? name + "_fp16" : name);
        for (const auto d : dims) {
            t->add_dims(d);
        }
        if (m_precision == OnnxPrecision::Float16) {
            t->set_data_type(onnx::TensorProto::FLOAT16);
            std::string raw(static_cast<std::size_t>(count) * 2U, '\0');
            for (std::int64_t i = 0; i < count; ++i) {
                const std::uint16_t h = toHalf(data[i]);
                std::memcpy(raw.data() + 2 * i, &h, 2);
            }
            t->set_raw_data(raw);
            onnx::NodeProto* cast = node("Cast", {name + "_fp16"}, {name});
            intAttribute(cast, "to", onnx::TensorProto::FLOAT);
        } else {
            t->set_data_type(onnx::TensorProto::FLOAT);
            t->set_raw_data(std::string(reinterpret_cast<const char*>(data),
                                        static_cast<std::size_t>(count) * sizeof(float)));
        }
        return name;
    }

    // Adds a float32 constant that is not a learned weight (kept float32 in both precisions).
    std::string constant(const std::string& name, const std::vector<std::int64_t>& dims,
                         const std::vector<float>& data) {
        onnx::TensorProto* t = m_graph->add_initializer();
        t->set_name(name);
        for (const auto d : dims) {
            t->add_dims(d);
        }
        t->set_data_type(onnx::TensorProto::FLOAT);
        t->set_raw_data(
            std::string(reinterpret_cast<const char*>(data.data()), data.size() * sizeof(float)));
        return name;
    }

    onnx::NodeProto* node(const std::string& op, const std::vector<std::string>& inputs,
                          const std::vector<std::string>& outputs) {
        onnx::NodeProto* n = m_graph->add_node();
        n->set_op_type(op);
        n->set_name(outputs.front() + "_" + op);
        for (const auto& i : inputs) {
            n->add_input(i);
        }
        for (const auto& o : outputs) {
            n->add_output(o);
        }
        return n;
    }

    static void intsAttribute(onnx::NodeProto* n, const std::string& name,
                              const std::vector<std::int64_t>& values) {
        onnx::AttributeProto* a = n->add_attribute();
        a->set_name(name);
        a->set_type(onnx::AttributeProto::INTS);
        for (const auto v : values) {
            a->add_ints(v);
        }
    }
    static void intAttribute(onnx::NodeProto* n, const std::string& name, std::int64_t value) {
        onnx::AttributeProto* a = n->add_attribute();
        a->set_name(name);
        a->set_type(onnx::AttributeProto::INT);
        a->set_i(value);
    }
    static void floatAttribute(onnx::NodeProto* n, const std::string& name, float value) {
        onnx::AttributeProto* a = n->add_attribute();
        a->set_name(name);
        a->set_type(onnx::AttributeProto::FLOAT);
        a->set_f(value);
    }

    void io(onnx::ValueInfoProto* v, const std::string& name,
            const std::vector<std::int64_t>& dims) {
        v->set_name(name);
        auto* tensor = v->mutable_type()->mutable_tensor_type();
        tensor->set_elem_type(onnx::TensorProto::FLOAT);
        auto* shape = tensor->mutable_shape();
        for (std::size_t i = 0; i < dims.size(); ++i) {
            auto* d = shape->add_dim();
            if (i == 0) {
                d->set_dim_param("N");
            } else {
                d->set_dim_value(dims[i]);
            }
        }
    }

private:
    onnx::GraphProto* m_graph;
    OnnxPrecision m_precision;
};

void startModel(onnx::ModelProto& proto, const std::string& docString) {
    proto.set_ir_version(7);
    proto.set_producer_name("neurohand-train");
    proto.set_producer_version("0.1.0");
    proto.set_doc_string(docString);
    onnx::OperatorSetIdProto* opset = proto.add_opset_import();
    opset->set_domain("");
    opset->set_version(11);
}

Result<void> saveModel(const onnx::ModelProto& proto, const std::filesystem::path& path) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out || !proto.SerializeToOstream(&out)) {
        return fail(ErrorCode::Io, path.string() + ": cannot write the ONNX encoder");
    }
    out.close();
    if (!out) {
        return fail(ErrorCode::Io, path.string() + ": write failed");
    }
    return {};
}

} // namespace

Result<void> exportEncoderOnnx(Cae& model, const std::filesystem::path& path,
                               OnnxPrecision precision) {
    torch::NoGradGuard noGrad;
    model->eval();
    const CaeOptions& o = model->options();
    onnx::ModelProto proto;
    startModel(proto, "NeuroHand CAE encoder: (N,12,1,250) normalised window -> latent");
    onnx::GraphProto* graph = proto.mutable_graph();
    graph->set_name("cae_encoder");
    GraphWriter g(graph, precision);
    g.io(graph->add_input(), "window", {-1, o.channels, 1, o.samples});

    std::string current = "window";
    for (std::size_t b = 0; b < model->convs.size(); ++b) {
        auto& conv = model->convs[b];
        auto& bn = model->norms[b];
        // Fold BatchNorm (eval statistics): W' = W·γ/√(σ²+ε), b' = (b − μ)·γ/√(σ²+ε) + β.
        const torch::Tensor scale = bn->weight / torch::sqrt(bn->running_var + bn->options.eps());
        const torch::Tensor w =
            (conv->weight * scale.view({-1, 1, 1, 1})).contiguous().to(torch::kFloat32);
        const torch::Tensor bias =
            ((conv->bias - bn->running_mean) * scale + bn->bias).contiguous().to(torch::kFloat32);
        const std::string id = std::to_string(b);
        const std::string wName = g.weight(
            "conv" + id + "_w", {w.size(0), w.size(1), w.size(2), w.size(3)}, w.data_ptr<float>());
        const std::string bName =
            g.weight("conv" + id + "_b", {bias.size(0)}, bias.data_ptr<float>());
        const auto k = w.size(3);
        onnx::NodeProto* c = g.node("Conv", {current, wName, bName}, {"conv" + id});
        GraphWriter::intsAttribute(c, "kernel_shape", {1, k});
        GraphWriter::intsAttribute(c, "pads", {0, k / 2, 0, k / 2});
        GraphWriter::intsAttribute(c, "strides", {1, 1});
        GraphWriter::intsAttribute(c, "dilations", {1, 1});
        GraphWriter::intAttribute(c, "group", 1);
        onnx::NodeProto* r = g.node("LeakyRelu", {"conv" + id}, {"act" + id});
        GraphWriter::floatAttribute(r, "alpha", static_cast<float>(o.leakySlope));
        onnx::NodeProto* p = g.node("MaxPool", {"act" + id}, {"pool" + id});
        GraphWriter::intsAttribute(p, "kernel_shape", {1, o.pool});
        GraphWriter::intsAttribute(p, "strides", {1, o.pool});
        GraphWriter::intsAttribute(p, "pads", {0, 0, 0, 0});
        current = "pool" + id;
    }
    if (o.globalPool) {
        g.node("GlobalAveragePool", {current}, {"gap"});
        current = "gap";
    }
    onnx::NodeProto* flatten = g.node("Flatten", {current}, {"flat"});
    GraphWriter::intAttribute(flatten, "axis", 1);
    const torch::Tensor lw = model->toLatent->weight.contiguous().to(torch::kFloat32);
    const torch::Tensor lb = model->toLatent->bias.contiguous().to(torch::kFloat32);
    const std::string lwName = g.weight("latent_w", {lw.size(0), lw.size(1)}, lw.data_ptr<float>());
    const std::string lbName = g.weight("latent_b", {lb.size(0)}, lb.data_ptr<float>());
    onnx::NodeProto* gemm = g.node("Gemm", {"flat", lwName, lbName}, {"latent"});
    GraphWriter::intAttribute(gemm, "transB", 1);
    GraphWriter::floatAttribute(gemm, "alpha", 1.0F);
    GraphWriter::floatAttribute(gemm, "beta", 1.0F);
    g.io(graph->add_output(), "latent", {-1, o.latentDims});
    return saveModel(proto, path);
}

Result<void> exportEncoderOnnx(ShallowNet& model, const std::filesystem::path& path,
                               OnnxPrecision precision) {
    torch::NoGradGuard noGrad;
    model->eval();
    const ShallowOptions& o = model->options();
    // Factorised: the temporal conv (1 → G, [1, k], bias t), the spatial conv (G → F, [C, 1], no
    // bias) and the batch normalisation are all linear, so together they are one Conv (C → F,
    // [1, k]) on the (N, C, 1, T) input, the 2-D form OpenCV 4.6 dnn imports:
    //   W[f, c, j] = Σ_g S[f, g, c] · T[g, j],   b[f] = Σ_g (Σ_c S[f, g, c]) · t[g].
    // Folded: W is the trained conv, b = 0. Then BatchNorm folded: W' = W·γ/√(σ²+ε),
    // b' = (b − μ)·γ/√(σ²+ε) + β. Computed in float64.
    torch::Tensor combined;
    torch::Tensor combinedBias = torch::zeros({o.spatialFilters}, torch::kFloat64);
    if (o.factorised) {
        const torch::Tensor t = model->temporal->weight.to(torch::kFloat64)
                                    .reshape({o.temporalFilters, o.temporalKernel});
        const torch::Tensor s = model->spatial->weight.to(torch::kFloat64)
                                    .reshape({o.spatialFilters, o.temporalFilters, o.channels});
        combined = torch::einsum("fgc,gj->fcj", {s, t});
        combinedBias = torch::matmul(s.sum(2), model->temporal->bias.to(torch::kFloat64));
    } else {
        combined = model->folded->weight.to(torch::kFloat64)
                       .reshape({o.spatialFilters, o.channels, o.temporalKernel});
    }
    auto& bn = model->norm;
    const torch::Tensor scale =
        bn->weight.to(torch::kFloat64) /
        torch::sqrt(bn->running_var.to(torch::kFloat64) + bn->options.eps());
    const torch::Tensor w = (combined * scale.view({-1, 1, 1}))
                                .reshape({o.spatialFilters, o.channels, 1, o.temporalKernel})
                                .to(torch::kFloat32)
                                .contiguous();
    const torch::Tensor bias = ((combinedBias - bn->running_mean.to(torch::kFloat64)) * scale +
                                bn->bias.to(torch::kFloat64))
                                   .to(torch::kFloat32)
                                   .contiguous();

    onnx::ModelProto proto;
    startModel(proto, "NeuroHand ShallowConvNet encoder: (N,12,1,250) normalised window -> "
                      "log mean-power features");
    onnx::GraphProto* graph = proto.mutable_graph();
    graph->set_name("shallow_encoder");
    GraphWriter g(graph, precision);
    g.io(graph->add_input(), "window", {-1, o.channels, 1, o.samples});
    const std::string wName =
        g.weight("conv_w", {w.size(0), w.size(1), w.size(2), w.size(3)}, w.data_ptr<float>());
    const std::string bName = g.weight("conv_b", {bias.size(0)}, bias.data_ptr<float>());
    onnx::NodeProto* c = g.node("Conv", {"window", wName, bName}, {"conv"});
    GraphWriter::intsAttribute(c, "kernel_shape", {1, o.temporalKernel});
    GraphWriter::intsAttribute(c, "pads", {0, 0, 0, 0});
    GraphWriter::intsAttribute(c, "strides", {1, 1});
    GraphWriter::intsAttribute(c, "dilations", {1, 1});
    GraphWriter::intAttribute(c, "group", 1);
    g.node("Mul", {"conv", "conv"}, {"square"});
    onnx::NodeProto* p = g.node("AveragePool", {"square"}, {"power"});
    GraphWriter::intsAttribute(p, "kernel_shape", {1, o.poolKernel});
    GraphWriter::intsAttribute(p, "strides", {1, o.poolStride});
    GraphWriter::intsAttribute(p, "pads", {0, 0, 0, 0});
    // log(x + ε) rather than Clip: OpenCV 4.6 imports Clip only in its opset-6 attribute form.
    const std::string epsName = g.constant("log_eps", {1}, {static_cast<float>(o.logEpsilon)});
    g.node("Add", {"power", epsName}, {"power_eps"});
    g.node("Log", {"power_eps"}, {"log_power"});
    onnx::NodeProto* flatten = g.node("Flatten", {"log_power"}, {"latent"});
    GraphWriter::intAttribute(flatten, "axis", 1);
    g.io(graph->add_output(), "latent", {-1, model->latentDims()});
    return saveModel(proto, path);
}

} // namespace neurohand::trainer
