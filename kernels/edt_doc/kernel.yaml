# The NUS document's EDT kernel as its 9.6.2 (Function 4) writes it: a free cell searches
# the whole grid with a float minDist, comparing each squared distance with minDist^2 and
# taking the square root when it improves. hls/edt_doc.cpp as RTL; kernels/edt is ours
# (integer compares in the bounded window, roots from a ROM).
kernel: edt_doc
description: Euclidean distance transform as the NUS document's 9.6.2 writes it (float minDist, sqrt on improvement)
top: edt_doc_kernel
sources: [../../rtl/edt_doc_kernel.sv]
ports:
  - {name: s_axis, role: input, width: 32}
  - {name: m_axis, role: output, width: 32}
variants:
  edt_doc: {resources: [xcup]}
golden:
  sources: [golden.cpp, ../../hls/edt_doc.cpp]
  input_generator: true
