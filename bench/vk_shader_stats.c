/* The GPU driver's own statistics (registers, instructions, spills) of compute shaders, through
 * Vulkan's VK_KHR_pipeline_executable_properties: the occupancy profile that OpenGL's program
 * binaries do not give. Each argument is a SPIR-V file of a compute shader whose set 0 has
 * storage buffers at bindings 0..2 and a uniform buffer at binding 3 (bench/vk_shader_stats.sh
 * makes them from the CLI's GPU render shader). Prints one "FILE<TAB>STAT<TAB>VALUE" line per
 * statistic. With VK_IR_DIR set, also writes the driver's internal representations of each
 * shader (its intermediate code, machine code where the driver gives it) there, one text file
 * each: VK_IR_DIR/NAME.EXECUTABLE.INDEX.txt. Not part of the build: cc -std=c99 -O2 -o vk_shader_stats vk_shader_stats.c -lvulkan */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <vulkan/vulkan.h>

static int fail(const char *what, VkResult r)
{
    fprintf(stderr, "vk_shader_stats: %s failed (VkResult %d)\n", what, (int)r);
    return 1;
}

static unsigned char *read_file(const char *path, size_t *size)
{
    FILE *f = fopen(path, "rb");
    unsigned char *data = NULL;
    long n;
    if (!f) return NULL;
    if (fseek(f, 0, SEEK_END) == 0 && (n = ftell(f)) > 0 && n % 4 == 0 && fseek(f, 0, SEEK_SET) == 0 &&
        (data = (unsigned char *)malloc((size_t)n)) && fread(data, 1, (size_t)n, f) == (size_t)n) {
        *size = (size_t)n;
    } else {
        free(data);
        data = NULL;
    }
    fclose(f);
    return data;
}

static void print_value(const char *file, const VkPipelineExecutableStatisticKHR *s)
{
    printf("%s\t%s\t", file, s->name);
    switch (s->format) {
    case VK_PIPELINE_EXECUTABLE_STATISTIC_FORMAT_BOOL32_KHR: printf("%s\n", s->value.b32 ? "true" : "false"); break;
    case VK_PIPELINE_EXECUTABLE_STATISTIC_FORMAT_INT64_KHR: printf("%lld\n", (long long)s->value.i64); break;
    case VK_PIPELINE_EXECUTABLE_STATISTIC_FORMAT_UINT64_KHR: printf("%llu\n", (unsigned long long)s->value.u64); break;
    default: printf("%g\n", s->value.f64); break;
    }
}

/* The driver's texts of executable ei (VK_IR_DIR, see above). */
static void dump_ir(VkDevice dev, const VkPipelineExecutableInfoKHR *ei, const char *path, const char *dir)
{
    PFN_vkGetPipelineExecutableInternalRepresentationsKHR get_ir =
        (PFN_vkGetPipelineExecutableInternalRepresentationsKHR)vkGetDeviceProcAddr(
            dev, "vkGetPipelineExecutableInternalRepresentationsKHR");
    VkPipelineExecutableInternalRepresentationKHR *ir;
    const char *base = strrchr(path, '/');
    uint32_t n = 0, i;
    if (!get_ir || get_ir(dev, ei, &n, NULL) != VK_SUCCESS || !n) {
        fprintf(stderr, "vk_shader_stats: %s: no internal representations\n", path);
        return;
    }
    ir = (VkPipelineExecutableInternalRepresentationKHR *)calloc(n, sizeof *ir);
    if (!ir) return;
    for (i = 0; i < n; i++) ir[i].sType = VK_STRUCTURE_TYPE_PIPELINE_EXECUTABLE_INTERNAL_REPRESENTATION_KHR;
    get_ir(dev, ei, &n, ir); /* sizes */
    for (i = 0; i < n; i++) ir[i].pData = ir[i].dataSize ? malloc(ir[i].dataSize) : NULL;
    if (get_ir(dev, ei, &n, ir) >= 0) {
        for (i = 0; i < n; i++) {
            char name[4096];
            FILE *f;
            snprintf(name, sizeof name, "%s/%s.%u.%u.txt", dir, base ? base + 1 : path, ei->executableIndex, i);
            if (!ir[i].pData || !(f = fopen(name, ir[i].isText ? "w" : "wb"))) continue;
            if (ir[i].isText) fprintf(f, "# %s: %s\n%s", ir[i].name, ir[i].description, (const char *)ir[i].pData);
            else fwrite(ir[i].pData, 1, ir[i].dataSize, f);
            fclose(f);
        }
    }
    for (i = 0; i < n; i++) free(ir[i].pData);
    free(ir);
}

static int stats_of(VkDevice dev, VkPipelineLayout layout, const char *path)
{
    const char *ir_dir = getenv("VK_IR_DIR");
    PFN_vkGetPipelineExecutablePropertiesKHR get_props =
        (PFN_vkGetPipelineExecutablePropertiesKHR)vkGetDeviceProcAddr(dev, "vkGetPipelineExecutablePropertiesKHR");
    PFN_vkGetPipelineExecutableStatisticsKHR get_stats =
        (PFN_vkGetPipelineExecutableStatisticsKHR)vkGetDeviceProcAddr(dev, "vkGetPipelineExecutableStatisticsKHR");
    size_t size = 0;
    unsigned char *code = read_file(path, &size);
    VkShaderModuleCreateInfo smi;
    VkComputePipelineCreateInfo cpi;
    VkPipelineInfoKHR pinfo;
    VkShaderModule module;
    VkPipeline pipe;
    VkResult r;
    uint32_t nexec = 0, e;
    if (!get_props || !get_stats) {
        free(code);
        return fail("pipeline executable entry points", VK_ERROR_EXTENSION_NOT_PRESENT);
    }
    if (!code) {
        fprintf(stderr, "vk_shader_stats: cannot read SPIR-V %s\n", path);
        return 1;
    }
    memset(&smi, 0, sizeof smi);
    smi.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO;
    smi.codeSize = size;
    smi.pCode = (const uint32_t *)code;
    r = vkCreateShaderModule(dev, &smi, NULL, &module);
    free(code);
    if (r != VK_SUCCESS) return fail("vkCreateShaderModule", r);
    memset(&cpi, 0, sizeof cpi);
    cpi.sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO;
    cpi.flags = VK_PIPELINE_CREATE_CAPTURE_STATISTICS_BIT_KHR;
    if (ir_dir) cpi.flags |= VK_PIPELINE_CREATE_CAPTURE_INTERNAL_REPRESENTATIONS_BIT_KHR;
    cpi.stage.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
    cpi.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    cpi.stage.module = module;
    cpi.stage.pName = "main";
    cpi.layout = layout;
    r = vkCreateComputePipelines(dev, VK_NULL_HANDLE, 1, &cpi, NULL, &pipe);
    vkDestroyShaderModule(dev, module, NULL);
    if (r != VK_SUCCESS) return fail("vkCreateComputePipelines", r);
    memset(&pinfo, 0, sizeof pinfo);
    pinfo.sType = VK_STRUCTURE_TYPE_PIPELINE_INFO_KHR;
    pinfo.pipeline = pipe;
    get_props(dev, &pinfo, &nexec, NULL);
    for (e = 0; e < nexec; e++) {
        VkPipelineExecutableInfoKHR ei;
        VkPipelineExecutableStatisticKHR *st;
        uint32_t n = 0, i;
        memset(&ei, 0, sizeof ei);
        ei.sType = VK_STRUCTURE_TYPE_PIPELINE_EXECUTABLE_INFO_KHR;
        ei.pipeline = pipe;
        ei.executableIndex = e;
        get_stats(dev, &ei, &n, NULL);
        st = (VkPipelineExecutableStatisticKHR *)calloc(n ? n : 1, sizeof *st);
        if (!st) return fail("calloc", VK_ERROR_OUT_OF_HOST_MEMORY);
        for (i = 0; i < n; i++) st[i].sType = VK_STRUCTURE_TYPE_PIPELINE_EXECUTABLE_STATISTIC_KHR;
        get_stats(dev, &ei, &n, st);
        for (i = 0; i < n; i++) print_value(path, &st[i]);
        free(st);
        if (ir_dir) dump_ir(dev, &ei, path, ir_dir);
    }
    vkDestroyPipeline(dev, pipe, NULL);
    return 0;
}

int main(int argc, char **argv)
{
    const char *ext = VK_KHR_PIPELINE_EXECUTABLE_PROPERTIES_EXTENSION_NAME;
    VkApplicationInfo app;
    VkInstanceCreateInfo ici;
    VkInstance inst;
    VkPhysicalDevice phys[8];
    VkPhysicalDeviceProperties props;
    VkPhysicalDevicePipelineExecutablePropertiesFeaturesKHR feat;
    VkPhysicalDeviceFeatures2 feats2;
    VkDeviceQueueCreateInfo qci;
    VkDeviceCreateInfo dci;
    VkDevice dev;
    VkDescriptorSetLayoutBinding b[4];
    VkDescriptorSetLayoutCreateInfo dli;
    VkDescriptorSetLayout dsl;
    VkPipelineLayoutCreateInfo pli;
    VkPipelineLayout layout;
    uint32_t nphys = 8, i;
    float prio = 1.0f;
    int bad = 0;
    VkResult r;
    if (argc < 2) {
        fprintf(stderr, "usage: vk_shader_stats SHADER.spv...\n");
        return 2;
    }
    memset(&app, 0, sizeof app);
    app.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO;
    app.apiVersion = VK_API_VERSION_1_1;
    memset(&ici, 0, sizeof ici);
    ici.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO;
    ici.pApplicationInfo = &app;
    if ((r = vkCreateInstance(&ici, NULL, &inst)) != VK_SUCCESS) return fail("vkCreateInstance", r);
    if ((r = vkEnumeratePhysicalDevices(inst, &nphys, phys)) < 0 || nphys == 0) return fail("no Vulkan device", r);
    vkGetPhysicalDeviceProperties(phys[0], &props);
    fprintf(stderr, "vk_shader_stats: %s, driver %u\n", props.deviceName, props.driverVersion);
    memset(&feat, 0, sizeof feat);
    feat.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PIPELINE_EXECUTABLE_PROPERTIES_FEATURES_KHR;
    feat.pipelineExecutableInfo = VK_TRUE;
    memset(&feats2, 0, sizeof feats2);
    feats2.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2;
    feats2.pNext = &feat;
    memset(&qci, 0, sizeof qci);
    qci.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO;
    qci.queueCount = 1;
    qci.pQueuePriorities = &prio;
    memset(&dci, 0, sizeof dci);
    dci.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO;
    dci.pNext = &feats2;
    dci.queueCreateInfoCount = 1;
    dci.pQueueCreateInfos = &qci;
    dci.enabledExtensionCount = 1;
    dci.ppEnabledExtensionNames = &ext;
    if ((r = vkCreateDevice(phys[0], &dci, NULL, &dev)) != VK_SUCCESS) return fail("vkCreateDevice (with the extension)", r);
    memset(b, 0, sizeof b);
    for (i = 0; i < 4; i++) {
        b[i].binding = i;
        b[i].descriptorType = i < 3 ? VK_DESCRIPTOR_TYPE_STORAGE_BUFFER : VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
        b[i].descriptorCount = 1;
        b[i].stageFlags = VK_SHADER_STAGE_COMPUTE_BIT;
    }
    memset(&dli, 0, sizeof dli);
    dli.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO;
    dli.bindingCount = 4;
    dli.pBindings = b;
    if ((r = vkCreateDescriptorSetLayout(dev, &dli, NULL, &dsl)) != VK_SUCCESS) return fail("vkCreateDescriptorSetLayout", r);
    memset(&pli, 0, sizeof pli);
    pli.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
    pli.setLayoutCount = 1;
    pli.pSetLayouts = &dsl;
    if ((r = vkCreatePipelineLayout(dev, &pli, NULL, &layout)) != VK_SUCCESS) return fail("vkCreatePipelineLayout", r);
    for (i = 1; i < (uint32_t)argc; i++) bad |= stats_of(dev, layout, argv[i]);
    vkDestroyPipelineLayout(dev, layout, NULL);
    vkDestroyDescriptorSetLayout(dev, dsl, NULL);
    vkDestroyDevice(dev, NULL);
    vkDestroyInstance(inst, NULL);
    return bad;
}
