#pragma once
//! A QOpenGLWidget that hosts a vtkGenericOpenGLRenderWindow (our replacement for VTK's Qt5-only
//! QVTKOpenGLNativeWidget, see docs/qt6-vtk.md). VTK renders into its own framebuffer in the widget's context
//! (NoBlit); paintGL blits that into the widget's framebuffer. Survives re-parenting: when Qt destroys the
//! context, VTK's GL resources are released and the next initializeGL starts again in the new context.
//! Events go to a vtkGenericRenderWindowInteractor whose renders are turned into update() calls.

#include <QOpenGLWidget>
#include <vector>
#include <vtkNew.h>
#include <vtkSmartPointer.h>

class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkObject;

namespace stewart::widgets {

class InteractorAdapter;

class VtkBridgeWidget : public QOpenGLWidget {
    Q_OBJECT
public:
    explicit VtkBridgeWidget(QWidget* parent = nullptr);
    ~VtkBridgeWidget() override;

    [[nodiscard]] vtkGenericOpenGLRenderWindow* renderWindow() const;
    [[nodiscard]] vtkGenericRenderWindowInteractor* interactor() const;

    //! Render at the next paint (coalesced by Qt).
    void scheduleRender();
    //! Number of GL contexts VTK was initialised in so far (1 after the first show; +1 per new context).
    [[nodiscard]] int contextCount() const { return context_count_; }
    //! Size of VTK's render window in device pixels.
    [[nodiscard]] QSize renderSize() const;
    //! Give VTK the widget's size in device pixels and its DPI (done before each paint anyway).
    void syncSize();

signals:
    void frameRendered();

protected:
    void initializeGL() override;
    void resizeGL(int w, int h) override;
    void paintGL() override;

private:
    void cleanupGL();
    void onWindowEvent(vtkObject* caller, unsigned long event, void* call_data);
    void onInteractorRender(vtkObject*, unsigned long, void*);

    vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
    vtkSmartPointer<vtkGenericRenderWindowInteractor> interactor_;
    InteractorAdapter* adapter_ = nullptr;
    std::vector<unsigned long> window_observers_;
    unsigned long render_observer_ = 0;
    QMetaObject::Connection context_connection_;
    bool in_paint_ = false;
    bool render_pending_ = true;
    double dpr_ = 0.0;
    int context_count_ = 0;
};

} // namespace stewart::widgets
