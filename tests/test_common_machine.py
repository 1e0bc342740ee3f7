"""The CPU description benchmark reports carry: a bare VM model name is not enough."""
from common.machine import cpu_model

X86 = """processor\t: 0
vendor_id\t: AuthenticAMD
cpu family\t: 25
model\t\t: 17
model name\t: AMD EPYC
flags\t\t: fpu sse2 avx2 fma avx512f avx512_vnni avx512_bf16 sha_ni

processor\t: 1
model name\t: Something Else
"""

ARM = """processor\t: 0
BogoMIPS\t: 108.00
Features\t: fp asimd evtstrm aes crc32 atomics asimdrdm lrcpc dcpop asimddp
CPU implementer\t: 0x41
CPU part\t: 0xd0b
"""


def test_an_x86_cpu_is_named_with_its_family_model_and_kernel_features():
    assert cpu_model(X86) == "AMD EPYC (family 25 model 17; features avx2 fma avx512f avx512_vnni avx512_bf16)"


def test_two_vms_of_one_model_name_on_other_silicon_are_told_apart():
    older = X86.replace("model\t\t: 17", "model\t\t: 1").replace(" avx512f avx512_vnni avx512_bf16", "")
    assert cpu_model(older) != cpu_model(X86) and cpu_model(older).startswith("AMD EPYC (family 25 model 1;")


def test_an_arm_cpu_without_a_model_name_is_named_by_its_part_and_dot_product_support():
    described = cpu_model(ARM)
    assert described.endswith("(implementer 0x41 part 0xd0b; features asimd asimddp)")


def test_no_cpuinfo_still_names_something():
    assert cpu_model("") != ""
