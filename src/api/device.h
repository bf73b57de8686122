// IDirect3DDevice8. One class, its methods split across device_<family>.cpp
// files by API family (the comment above each group names the file). The
// device validates every argument, counts references, records state and
// freezes each draw for the pipeline; it never rasterises anything itself.
#pragma once

#include <d3d8.h>

#include <array>
#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <unordered_map>
#include <vector>

#include "api/bound_object.h"
#include "api/cursor_gamma.h"
#include "api/device_object.h"
#include "api/device_state.h"
#include "api/draw_request.h"
#include "api/shader_table.h"

namespace d3d8cpu::pipeline {
struct DrawCall;
class DrawQueue;
struct OutputState;
struct PixelRect;
struct RasterState;
}

namespace d3d8cpu::api {

class Direct3D8;
class DrawMerge;
class SampledTextureCache;
struct FrozenGeometry;
struct FrozenOutput;
struct FrozenPixel;
struct FrozenState;
class Surface;
class SwapChain;
class StateBlock;
class VertexBuffer;
struct StateMask;

class Device final : public IDirect3DDevice8 {
public:
    // Validates nothing: Direct3D8::CreateDevice checks the arguments first.
    Device(Direct3D8& direct3d, const D3DDEVICE_CREATION_PARAMETERS& creation);
    ~Device();
    Device(const Device&) = delete;
    Device& operator=(const Device&) = delete;

    // IUnknown (device_lifetime.cpp)
    HRESULT STDMETHODCALLTYPE QueryInterface(REFIID riid, void** ppvObj) override;
    ULONG STDMETHODCALLTYPE AddRef() override;
    ULONG STDMETHODCALLTYPE Release() override;

    // lifetime (device_lifetime.cpp)
    HRESULT STDMETHODCALLTYPE GetDirect3D(IDirect3D8** ppD3D8) override;
    HRESULT STDMETHODCALLTYPE GetDeviceCaps(D3DCAPS8* pCaps) override;
    HRESULT STDMETHODCALLTYPE GetDisplayMode(D3DDISPLAYMODE* pMode) override;
    HRESULT STDMETHODCALLTYPE GetCreationParameters(D3DDEVICE_CREATION_PARAMETERS* pParameters) override;
    HRESULT STDMETHODCALLTYPE GetInfo(DWORD DevInfoID, void* pDevInfoStruct, DWORD DevInfoStructSize) override;

    // cursor gamma (device_cursor_gamma.cpp)
    HRESULT STDMETHODCALLTYPE SetCursorProperties(UINT XHotSpot, UINT YHotSpot, IDirect3DSurface8* pCursorBitmap) override;
    void STDMETHODCALLTYPE SetCursorPosition(UINT XScreenSpace, UINT YScreenSpace, DWORD Flags) override;
    BOOL STDMETHODCALLTYPE ShowCursor(BOOL bShow) override;
    HRESULT STDMETHODCALLTYPE GetRasterStatus(D3DRASTER_STATUS* pRasterStatus) override;
    void STDMETHODCALLTYPE SetGammaRamp(DWORD flags, const D3DGAMMARAMP* ramp) override;
    void STDMETHODCALLTYPE GetGammaRamp(D3DGAMMARAMP* pRamp) override;

    // swap chain (device_swap_chain.cpp; Reset and TestCooperativeLevel in device_reset.cpp)
    HRESULT STDMETHODCALLTYPE TestCooperativeLevel() override;
    HRESULT STDMETHODCALLTYPE CreateAdditionalSwapChain(D3DPRESENT_PARAMETERS* pPresentationParameters, IDirect3DSwapChain8** pSwapChain) override;
    HRESULT STDMETHODCALLTYPE Reset(D3DPRESENT_PARAMETERS* pPresentationParameters) override;
    HRESULT STDMETHODCALLTYPE Present(const RECT* src_rect, const RECT* dst_rect, HWND dst_window_override, const RGNDATA* dirty_region) override;
    HRESULT STDMETHODCALLTYPE GetBackBuffer(UINT BackBuffer, D3DBACKBUFFER_TYPE Type, IDirect3DSurface8** ppBackBuffer) override;
    HRESULT STDMETHODCALLTYPE GetFrontBuffer(IDirect3DSurface8* pDestSurface) override;

    // scene (device_scene.cpp)
    HRESULT STDMETHODCALLTYPE BeginScene() override;
    HRESULT STDMETHODCALLTYPE EndScene() override;

    // resources (device_resources.cpp)
    UINT STDMETHODCALLTYPE GetAvailableTextureMem() override;
    HRESULT STDMETHODCALLTYPE ResourceManagerDiscardBytes(DWORD Bytes) override;
    HRESULT STDMETHODCALLTYPE CreateTexture(UINT Width, UINT Height, UINT Levels, DWORD Usage, D3DFORMAT Format, D3DPOOL Pool, IDirect3DTexture8** ppTexture) override;
    HRESULT STDMETHODCALLTYPE CreateVolumeTexture(UINT Width, UINT Height, UINT Depth, UINT Levels, DWORD Usage, D3DFORMAT Format, D3DPOOL Pool, IDirect3DVolumeTexture8** ppVolumeTexture) override;
    HRESULT STDMETHODCALLTYPE CreateCubeTexture(UINT EdgeLength, UINT Levels, DWORD Usage, D3DFORMAT Format, D3DPOOL Pool, IDirect3DCubeTexture8** ppCubeTexture) override;
    HRESULT STDMETHODCALLTYPE CreateVertexBuffer(UINT Length, DWORD Usage, DWORD FVF, D3DPOOL Pool, IDirect3DVertexBuffer8** ppVertexBuffer) override;
    HRESULT STDMETHODCALLTYPE CreateIndexBuffer(UINT Length, DWORD Usage, D3DFORMAT Format, D3DPOOL Pool, IDirect3DIndexBuffer8** ppIndexBuffer) override;
    HRESULT STDMETHODCALLTYPE CreateRenderTarget(UINT Width, UINT Height, D3DFORMAT Format, D3DMULTISAMPLE_TYPE MultiSample, BOOL Lockable, IDirect3DSurface8** ppSurface) override;
    HRESULT STDMETHODCALLTYPE CreateDepthStencilSurface(UINT Width, UINT Height, D3DFORMAT Format, D3DMULTISAMPLE_TYPE MultiSample, IDirect3DSurface8** ppSurface) override;
    HRESULT STDMETHODCALLTYPE CreateImageSurface(UINT Width, UINT Height, D3DFORMAT Format, IDirect3DSurface8** ppSurface) override;

    // surfaces (device_surfaces.cpp)
    HRESULT STDMETHODCALLTYPE CopyRects(IDirect3DSurface8* src_surface, const RECT* src_rects, UINT rect_count, IDirect3DSurface8* dst_surface, const POINT* dst_points) override;
    HRESULT STDMETHODCALLTYPE UpdateTexture(IDirect3DBaseTexture8* pSourceTexture, IDirect3DBaseTexture8* pDestinationTexture) override;
    HRESULT STDMETHODCALLTYPE SetRenderTarget(IDirect3DSurface8* pRenderTarget, IDirect3DSurface8* pNewZStencil) override;
    HRESULT STDMETHODCALLTYPE GetRenderTarget(IDirect3DSurface8** ppRenderTarget) override;
    HRESULT STDMETHODCALLTYPE GetDepthStencilSurface(IDirect3DSurface8** ppZStencilSurface) override;

    // clear (device_clear.cpp)
    HRESULT STDMETHODCALLTYPE Clear(DWORD rect_count, const D3DRECT* rects, DWORD flags, D3DCOLOR color, float z, DWORD stencil) override;

    // state (device_state.cpp)
    HRESULT STDMETHODCALLTYPE SetTransform(D3DTRANSFORMSTATETYPE state, const D3DMATRIX* matrix) override;
    HRESULT STDMETHODCALLTYPE GetTransform(D3DTRANSFORMSTATETYPE State, D3DMATRIX* pMatrix) override;
    HRESULT STDMETHODCALLTYPE MultiplyTransform(D3DTRANSFORMSTATETYPE state, const D3DMATRIX* matrix) override;
    HRESULT STDMETHODCALLTYPE SetViewport(const D3DVIEWPORT8* viewport) override;
    HRESULT STDMETHODCALLTYPE GetViewport(D3DVIEWPORT8* pViewport) override;
    HRESULT STDMETHODCALLTYPE SetMaterial(const D3DMATERIAL8* material) override;
    HRESULT STDMETHODCALLTYPE GetMaterial(D3DMATERIAL8* pMaterial) override;
    HRESULT STDMETHODCALLTYPE SetClipPlane(DWORD index, const float* plane) override;
    HRESULT STDMETHODCALLTYPE GetClipPlane(DWORD Index, float* pPlane) override;
    HRESULT STDMETHODCALLTYPE SetRenderState(D3DRENDERSTATETYPE State, DWORD Value) override;
    HRESULT STDMETHODCALLTYPE GetRenderState(D3DRENDERSTATETYPE State, DWORD* pValue) override;
    HRESULT STDMETHODCALLTYPE SetClipStatus(const D3DCLIPSTATUS8* clip_status) override;
    HRESULT STDMETHODCALLTYPE GetClipStatus(D3DCLIPSTATUS8* pClipStatus) override;

    // lights (device_lights.cpp)
    HRESULT STDMETHODCALLTYPE SetLight(DWORD index, const D3DLIGHT8* light) override;
    HRESULT STDMETHODCALLTYPE GetLight(DWORD Index, D3DLIGHT8* pLight) override;
    HRESULT STDMETHODCALLTYPE LightEnable(DWORD Index, BOOL Enable) override;
    HRESULT STDMETHODCALLTYPE GetLightEnable(DWORD Index, BOOL* pEnable) override;

    // texture stages (device_texture_stages.cpp)
    HRESULT STDMETHODCALLTYPE GetTexture(DWORD Stage, IDirect3DBaseTexture8** ppTexture) override;
    HRESULT STDMETHODCALLTYPE SetTexture(DWORD Stage, IDirect3DBaseTexture8* pTexture) override;
    HRESULT STDMETHODCALLTYPE GetTextureStageState(DWORD Stage, D3DTEXTURESTAGESTATETYPE Type, DWORD* pValue) override;
    HRESULT STDMETHODCALLTYPE SetTextureStageState(DWORD Stage, D3DTEXTURESTAGESTATETYPE Type, DWORD Value) override;
    HRESULT STDMETHODCALLTYPE ValidateDevice(DWORD* pNumPasses) override;
    HRESULT STDMETHODCALLTYPE SetPaletteEntries(UINT palette_idx, const PALETTEENTRY* entries) override;
    HRESULT STDMETHODCALLTYPE GetPaletteEntries(UINT PaletteNumber, PALETTEENTRY* pEntries) override;
    HRESULT STDMETHODCALLTYPE SetCurrentTexturePalette(UINT PaletteNumber) override;
    HRESULT STDMETHODCALLTYPE GetCurrentTexturePalette(UINT* PaletteNumber) override;

    // state blocks (device_state_blocks.cpp)
    HRESULT STDMETHODCALLTYPE BeginStateBlock() override;
    HRESULT STDMETHODCALLTYPE EndStateBlock(DWORD* pToken) override;
    HRESULT STDMETHODCALLTYPE ApplyStateBlock(DWORD Token) override;
    HRESULT STDMETHODCALLTYPE CaptureStateBlock(DWORD Token) override;
    HRESULT STDMETHODCALLTYPE DeleteStateBlock(DWORD Token) override;
    HRESULT STDMETHODCALLTYPE CreateStateBlock(D3DSTATEBLOCKTYPE Type, DWORD* pToken) override;

    // streams (device_streams.cpp)
    HRESULT STDMETHODCALLTYPE SetStreamSource(UINT StreamNumber, IDirect3DVertexBuffer8* pStreamData, UINT Stride) override;
    HRESULT STDMETHODCALLTYPE GetStreamSource(UINT StreamNumber, IDirect3DVertexBuffer8** ppStreamData, UINT* pStride) override;
    HRESULT STDMETHODCALLTYPE SetIndices(IDirect3DIndexBuffer8* pIndexData, UINT BaseVertexIndex) override;
    HRESULT STDMETHODCALLTYPE GetIndices(IDirect3DIndexBuffer8** ppIndexData, UINT* pBaseVertexIndex) override;

    // shaders (device_shaders.cpp)
    HRESULT STDMETHODCALLTYPE CreateVertexShader(const DWORD* declaration, const DWORD* byte_code, DWORD* shader, DWORD usage) override;
    HRESULT STDMETHODCALLTYPE SetVertexShader(DWORD Handle) override;
    HRESULT STDMETHODCALLTYPE GetVertexShader(DWORD* pHandle) override;
    HRESULT STDMETHODCALLTYPE DeleteVertexShader(DWORD Handle) override;
    HRESULT STDMETHODCALLTYPE SetVertexShaderConstant(DWORD reg_idx, const void* data, DWORD count) override;
    HRESULT STDMETHODCALLTYPE GetVertexShaderConstant(DWORD Register, void* pConstantData, DWORD ConstantCount) override;
    HRESULT STDMETHODCALLTYPE GetVertexShaderDeclaration(DWORD Handle, void* pData, DWORD* pSizeOfData) override;
    HRESULT STDMETHODCALLTYPE GetVertexShaderFunction(DWORD Handle, void* pData, DWORD* pSizeOfData) override;
    HRESULT STDMETHODCALLTYPE CreatePixelShader(const DWORD* byte_code, DWORD* shader) override;
    HRESULT STDMETHODCALLTYPE SetPixelShader(DWORD Handle) override;
    HRESULT STDMETHODCALLTYPE GetPixelShader(DWORD* pHandle) override;
    HRESULT STDMETHODCALLTYPE DeletePixelShader(DWORD Handle) override;
    HRESULT STDMETHODCALLTYPE SetPixelShaderConstant(DWORD reg_idx, const void* data, DWORD count) override;
    HRESULT STDMETHODCALLTYPE GetPixelShaderConstant(DWORD Register, void* pConstantData, DWORD ConstantCount) override;
    HRESULT STDMETHODCALLTYPE GetPixelShaderFunction(DWORD Handle, void* pData, DWORD* pSizeOfData) override;

    // draw (device_draw.cpp)
    HRESULT STDMETHODCALLTYPE DrawPrimitive(D3DPRIMITIVETYPE PrimitiveType, UINT StartVertex, UINT PrimitiveCount) override;
    HRESULT STDMETHODCALLTYPE DrawIndexedPrimitive(D3DPRIMITIVETYPE PrimitiveType, UINT minIndex, UINT NumVertices, UINT startIndex, UINT primCount) override;
    HRESULT STDMETHODCALLTYPE DrawPrimitiveUP(D3DPRIMITIVETYPE primitive_type, UINT primitive_count, const void* data, UINT stride) override;
    HRESULT STDMETHODCALLTYPE DrawIndexedPrimitiveUP(D3DPRIMITIVETYPE primitive_type, UINT min_vertex_idx, UINT vertex_count, UINT primitive_count, const void* index_data, D3DFORMAT index_format, const void* data, UINT stride) override;
    HRESULT STDMETHODCALLTYPE ProcessVertices(UINT SrcStartIndex, UINT DestIndex, UINT VertexCount, IDirect3DVertexBuffer8* pDestBuffer, DWORD Flags) override;
    HRESULT STDMETHODCALLTYPE DrawRectPatch(UINT handle, const float* segment_count, const D3DRECTPATCH_INFO* patch_info) override;
    HRESULT STDMETHODCALLTYPE DrawTriPatch(UINT handle, const float* segment_count, const D3DTRIPATCH_INFO* patch_info) override;
    HRESULT STDMETHODCALLTYPE DeletePatch(UINT Handle) override;
    // Internal interface, for the objects the device hands out
    // (device_lifetime.cpp).

    // Every object the device hands out is registered under the pointer the
    // application holds, so that pointers coming back in (SetTexture,
    // SetRenderTarget, CopyRects...) are recognised without calling through
    // their vtable, and objects of another device are refused.
    void adoptObject(DeviceObject& object);
    void forgetObject(DeviceObject& object);
    DeviceObject* findObject(const void* pointer) const;
    template <class T>
    T* find(const void* pointer) const {
        return dynamic_cast<T*>(findObject(pointer));
    }

    // Held by every public method: engaged only on D3DCREATE_MULTITHREADED
    // devices (the runtime's one lock per device).
    std::unique_lock<std::recursive_mutex> lock() const;

    // Presentation set-up, shared by CreateDevice and Reset. initialize()
    // (device_swap_chain.cpp) builds the implicit swap chain, its back buffers
    // and the auto depth-stencil from parameters that validatePresentParameters
    // (present_parameters.h) accepted and resolved, and sets every state to its
    // default. setDisplayMode() records the mode GetDisplayMode reports
    // (PresentSetup::displayMode).
    HRESULT initialize(const D3DPRESENT_PARAMETERS& parameters);
    void setDisplayMode(const D3DDISPLAYMODE& mode) { m_displayMode = mode; }
    const D3DDISPLAYMODE& displayMode() const { return m_displayMode; }
    // The ramp Present applies (identity until SetGammaRamp).
    const D3DGAMMARAMP& gammaRamp() const { return m_gammaRamp; }
    // Between BeginScene and EndScene; Reset ends a scene in progress.
    bool inScene() const { return m_inScene; }
    void endSceneForReset() { m_inScene = false; }
    // Presentation, render targets and video memory (device_swap_chain.cpp,
    // device_reset.cpp, device_resources.cpp).
    // The current render target and depth-stencil surface (nullptr: none),
    // for the draws that render into them.
    Surface* renderTarget() const { return m_renderTarget.get(); }
    Surface* depthStencil() const { return m_depthStencil.get(); }
    // D3DERR_DEVICENOTRESET: a Reset failed and no Reset has succeeded since.
    bool isLost() const { return m_notReset; }
    // The video memory DEFAULT-pool resources and the device copies of
    // MANAGED ones take. reserve fails (false) when even after evicting the
    // managed copies the bytes do not fit in kVideoMemoryBytes.
    static constexpr size_t kVideoMemoryBytes = size_t(1) << 30;
    bool reserveVideoMemory(size_t bytes);
    void releaseVideoMemory(size_t bytes);
    // A back buffer or depth-stencil surface whose owner goes while the
    // application still references it (or it is still bound): the device
    // keeps it until the device itself goes.
    void keepOrphan(std::unique_ptr<Surface> surface);

    const D3DCAPS8& caps() const { return m_caps; }
    const D3DDEVICE_CREATION_PARAMETERS& creationParameters() const { return m_creation; }
    // The renderer's thread count, fixed at creation (D3D8CPU_THREADS).
    unsigned renderThreads() const { return m_threads; }
    // Waits until every queued draw is rendered and folds their clip codes
    // into the clip status. Called before anything reads or writes memory a
    // queued draw may use (locks, copies, Clear, Present, ...; see
    // ARCHITECTURE.md, "Threads and the front end").
    void flushRendering();
    // Calls rows(context, first, end) over bands that partition rows
    // [0, count), each band a target tile row on the thread that renders the
    // tiles in it (Renderer::forEachBand); one band before the first draw.
    // Only after flushRendering(), before the next draw.
    void forEachRenderBand(uint32_t count, void (*rows)(void* context, uint32_t first, uint32_t end), void* context);
    // D3DCREATE_PUREDEVICE: the Get* calls that return state are refused.
    bool isPure() const { return (m_creation.BehaviorFlags & D3DCREATE_PUREDEVICE) != 0; }

    // Recorded state (device_state.cpp).
    // Every state to its documented default, as at creation and after Reset:
    // the render and texture stage state tables, identity transforms, default
    // material and clip status, no lights, nothing bound, shaders 0, the
    // viewport over the current render target (so call this after binding
    // it). Shaders, palettes and state blocks are kept.
    void resetState(const D3DPRESENT_PARAMETERS& parameters);
    // SetRenderTarget's side effect: the viewport covers the whole current
    // render target, MinZ 0, MaxZ 1. Acts on the device even while a state
    // block is being recorded (reference §2.5).
    void resetViewport();
    // What the Set* calls stored, for the draw that freezes it.
    const DeviceState& state() const { return m_state; }
    const ShaderTable& shaders() const { return m_shaders; }
    // The 256 entries of a palette, or nullptr when it was never set.
    const PALETTEENTRY* paletteEntries(UINT palette) const;

private:
    // CreateRenderTarget / CreateDepthStencilSurface: D3DERR_NOTAVAILABLE
    // (and *ppSurface NULL) when `format` cannot have `samples` samples here
    // (device_resources.cpp).
    HRESULT checkSurfaceSamples(const char* method, D3DFORMAT format, D3DMULTISAMPLE_TYPE samples,
                                IDirect3DSurface8** ppSurface);
    // Hands a validated draw to the pipeline (device_draw_submit.cpp): freezes
    // the state it needs and renders it.
    HRESULT submitDraw(const DrawRequest& request);
    // ProcessVertices after validation (the vertex pipeline implements it):
    // runs `vertexCount` vertices from `srcStartIndex` of the current streams
    // through vertex processing into `destination` from `destIndex`.
    HRESULT processVertices(UINT srcStartIndex, UINT destIndex, UINT vertexCount, VertexBuffer& destination,
                            DWORD flags);

    // Draw freezing: each fills its part of the frozen draw (device_freeze_*.cpp).
    // Geometry: streams (UP data copied), indices, vertex layout, vertex
    // processing and primitive state.
    // slotCopy: the queue slot's buffer for a UP draw's small copies
    // (DrawQueue::acquiredCopy), or null (the ring below).
    void freezeGeometry(const DrawRequest& request, pipeline::DrawCall& draw, uint8_t* slotCopy) const;
    void freezeGeometryState(FrozenGeometry& geometry) const;
    // Each group as the next draw freezes it, converted again first where a
    // Set* call (or a target, texture or view) changed it. currentPixel may
    // flush: a MANAGED texture's upload waits for the queued draws.
    const FrozenGeometry& currentGeometry() const;
    const FrozenPixel& currentPixel() const;
    const FrozenOutput& currentOutput() const;
    // The last frozen state groups (frozen_state.h), made on first use; and
    // what a Set* call calls with the groups (FrozenGroup bits) it may change,
    // so that the next draw converts them again.
    FrozenState& frozenState() const;
    void stateChanged(unsigned groups);

    // Where a Set* call writes: the block being recorded, or the device.
    DeviceState& targetState();
    // The mask to mark while recording; nullptr when not recording.
    StateMask* recordingMask();

    // draw freezing: each fills its part of the frozen draw from m_state
    void freezePixel(pipeline::DrawCall& draw) const;  // device_freeze_pixel.cpp
    void freezePixelState(FrozenPixel& pixel) const;
    // Render target, depth-stencil buffer, raster and output states
    // (device_freeze_output.cpp); false when the draw can change no pixel.
    bool freezeOutput(pipeline::DrawCall& draw) const;
    bool freezeOutputState(pipeline::OutputState& output, pipeline::RasterState& raster) const;

    // lifetime
    Direct3D8& m_direct3d;
    std::atomic<ULONG> m_refs{1};
    const D3DDEVICE_CREATION_PARAMETERS m_creation;
    const unsigned m_threads;  // the renderer's threads (device_threads.h)
    D3DCAPS8 m_caps{};
    std::unique_ptr<std::recursive_mutex> m_mutex;
    std::unordered_map<const void*, DeviceObject*> m_objects;

    // presentation: swap chains, scene, gamma, cursor
    // Builds the implicit swap chain and auto depth-stencil for resolved
    // parameters, binds them and resets every state; the old ones go only
    // once the new ones exist (device_swap_chain.cpp).
    HRESULT buildPresentation(const char* method, const D3DPRESENT_PARAMETERS& parameters);
    // Reset's refusal (reference §2.3): the application still holds a
    // DEFAULT-pool object or an implicit surface.
    bool defaultPoolObjectsHeld() const;
    void evictManagedResources();
    void releaseSurface(std::unique_ptr<Surface> surface);

    std::unique_ptr<SwapChain> m_swapChain;
    D3DDISPLAYMODE m_displayMode{};
    bool m_inScene = false;
    D3DGAMMARAMP m_gammaRamp = identityGammaRamp();
    CursorState m_cursor;

    // the software renderer and its queue of frozen draws (made by the first
    // draw; shared_ptr so that this header needs no pipeline types)
    std::shared_ptr<pipeline::DrawQueue> m_renderer;
    mutable std::unique_ptr<FrozenState> m_frozen;
    // The UP draws being merged into the acquired slot (draw_merge.h), made
    // with the renderer; null on the REF device, which renders each draw as
    // it comes (the oracle of the merge as of every fast path).
    std::unique_ptr<DrawMerge> m_merge;
    // The merge as one queued draw (flushRendering and every draw that
    // does not merge commit it first).
    void commitMergedDraw();
    // Appends the draw to the merge when the state it freezes is the merged one's.
    bool mergeDraw(const DrawRequest& request);
    // What a draw does to its texture targets (their caches, dirty state).
    void targetsRenderedInto(const pipeline::PixelRect& scissor, bool depthStencil);
    // Sampled views of the bound textures, reused from draw to draw.
    std::unique_ptr<SampledTextureCache> m_sampledTextures;
    // The UP draws' copies of the user arrays, taken round the ring and reused
    // once no queued draw holds them (the ring is longer than the draw queue).
    std::shared_ptr<std::vector<uint8_t>>& nextUserCopy() const;
    mutable std::array<std::shared_ptr<std::vector<uint8_t>>, 1280> m_userCopies;
    mutable size_t m_nextUserCopy = 0;
    std::unique_ptr<Surface> m_autoDepthStencil;
    std::vector<std::unique_ptr<Surface>> m_orphans;
    bool m_notReset = false;
    std::atomic<size_t> m_videoMemoryUsed{0};

    // render target and depth-stencil binding
    Bound<Surface> m_renderTarget;
    Bound<Surface> m_depthStencil;

    // recorded state, state blocks, shaders, palettes
    DeviceState m_state;
    std::unique_ptr<StateBlock> m_recording;  // between BeginStateBlock and EndStateBlock
    std::map<DWORD, std::unique_ptr<StateBlock>> m_stateBlocks;
    DWORD m_nextStateBlock = 1;
    ShaderTable m_shaders;
    std::unordered_map<UINT, std::array<PALETTEENTRY, 256>> m_palettes;
};

}  // namespace d3d8cpu::api
